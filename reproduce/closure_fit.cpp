#include "reproduce/closure_fit.h"

#include <cmath>
#include <cstdio>
#include <set>

#include "analysis/statistics.h"

namespace grainflow::reproduce {
namespace {
double term_value(const std::string& t, double phi, double e) {
  if (t == "1") return 1.0;
  if (t == "phi") return phi;
  if (t == "1-e") return 1.0 - e;
  return phi * (1.0 - e);
}
}  // namespace

std::string ClosureFit::form() const {
  if (terms.empty()) return "no fit";
  std::string s = "R =";
  for (std::size_t k = 0; k < terms.size(); ++k) {
    char b[64];
    const double c = coefficients[k];
    std::snprintf(b, sizeof b, k == 0 ? " %.4g" : (c < 0 ? " − %.4g" : " + %.4g"), k == 0 ? c : std::abs(c));
    s += b;
    if (terms[k] == "phi") s += " φ";
    if (terms[k] == "1-e") s += " (1 − e)";
    if (terms[k] == "phi*(1-e)") s += " φ(1 − e)";
  }
  return s;
}

double ClosureFit::evaluate(double phi, double e) const {
  double r = 0.0;
  for (std::size_t k = 0; k < terms.size(); ++k) r += coefficients[k] * term_value(terms[k], phi, e);
  return terms.empty() ? NAN : r;
}

ClosureFit fit_closure_ratio(const std::vector<ClosureSample>& samples) {
  ClosureFit f;
  std::vector<ClosureSample> s;
  for (const ClosureSample& x : samples)
    if (std::isfinite(x.ratio) && std::isfinite(x.ratio_standard_error)) s.push_back(x);
  f.points = s.size();
  if (s.empty()) {
    f.note = "no usable points";
    return f;
  }
  std::set<double> phis, es;
  for (const auto& x : s) {
    phis.insert(x.packing_fraction);
    es.insert(x.restitution);
  }
  f.terms = {"1"};
  std::vector<std::string> dropped;
  if (phis.size() >= 2) f.terms.push_back("phi"); else dropped.push_back("φ terms (one φ only)");
  if (es.size() >= 2) f.terms.push_back("1-e"); else dropped.push_back("(1 − e) terms (one e only)");
  if (phis.size() >= 2 && es.size() >= 2) {
    if (s.size() >= 5) f.terms.push_back("phi*(1-e)");
    else dropped.push_back("the φ(1 − e) term (needs ≥ 5 points for a residual)");
  }
  while (f.terms.size() > 1 && s.size() <= f.terms.size()) {
    dropped.push_back("the " + f.terms.back() + " term (no residual degree of freedom)");
    f.terms.pop_back();
  }
  f.full_form = f.terms.size() == 4;
  if (!dropped.empty()) {
    f.note = "grid too small for the full form R = c0 + c1 φ + c2 (1 − e) + c3 φ(1 − e): dropped ";
    for (std::size_t k = 0; k < dropped.size(); ++k) f.note += (k ? ", " : "") + dropped[k];
  }
  const auto n = static_cast<Eigen::Index>(s.size()), p = static_cast<Eigen::Index>(f.terms.size());
  Eigen::MatrixXd design(n, p);
  Eigen::VectorXd y(n), w(n);
  bool weighted = true;
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < p; ++j)
      design(i, j) = term_value(f.terms[static_cast<std::size_t>(j)], s[i].packing_fraction, s[i].restitution);
    y[i] = s[i].ratio;
    if (!(s[i].ratio_standard_error > 0)) weighted = false;
    else w[i] = 1.0 / (s[i].ratio_standard_error * s[i].ratio_standard_error);
  }
  const analysis::LinearFit fit =
      weighted ? analysis::least_squares(design, y, w, n > p) : analysis::least_squares(design, y);
  for (Eigen::Index j = 0; j < p; ++j) {
    f.coefficients.push_back(fit.coefficients[j]);
    f.standard_errors.push_back(std::sqrt(fit.covariance(j, j)));
  }
  f.residual_rms = std::sqrt(fit.residuals.squaredNorm() / static_cast<double>(n));
  f.reduced_chi_square = weighted && n > p ? fit.residual_sum_of_squares / static_cast<double>(n - p) : NAN;
  return f;
}

}  // namespace grainflow::reproduce
