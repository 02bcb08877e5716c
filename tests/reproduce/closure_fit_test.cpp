#include <catch2/catch.hpp>
#include <cmath>

#include "reproduce/closure_fit.h"

using namespace grainflow::reproduce;

TEST_CASE("closure fit recovers an exact bilinear ratio on a 3 × 3 grid", "[extract][fit]") {
  std::vector<ClosureSample> s;
  for (double phi : {0.1, 0.2, 0.3})
    for (double e : {0.7, 0.8, 0.9}) {
      const double r = 0.95 + 0.2 * phi - 0.3 * (1 - e) + 0.5 * phi * (1 - e);
      s.push_back({phi, e, r, 0.01});
    }
  const ClosureFit f = fit_closure_ratio(s);
  REQUIRE(f.full_form);
  CHECK(f.note.empty());
  CHECK(f.coefficients[0] == Approx(0.95).margin(1e-9));
  CHECK(f.coefficients[1] == Approx(0.2).margin(1e-9));
  CHECK(f.coefficients[2] == Approx(-0.3).margin(1e-9));
  CHECK(f.coefficients[3] == Approx(0.5).margin(1e-9));
  CHECK(f.residual_rms < 1e-9);
  CHECK(f.evaluate(0.25, 0.85) == Approx(0.95 + 0.05 - 0.045 + 0.01875));
  CHECK(f.form().find("φ(1 − e)") != std::string::npos);
}

TEST_CASE("closure fit: residual of noisy data, and reduced forms for small grids", "[extract][fit]") {
  std::vector<ClosureSample> s;
  int k = 0;
  for (double phi : {0.1, 0.2, 0.3})
    for (double e : {0.8, 0.9}) s.push_back({phi, e, 1.0 + ((k++ % 2) ? 0.02 : -0.02), 0.02});
  const ClosureFit f = fit_closure_ratio(s);
  CHECK(f.full_form);
  CHECK(f.residual_rms > 0.0);
  CHECK(f.residual_rms < 0.03);

  const ClosureFit one_e = fit_closure_ratio({{0.1, 0.9, 1.0, 0.01}, {0.2, 0.9, 1.1, 0.01}, {0.3, 0.9, 1.2, 0.01}});
  CHECK_FALSE(one_e.full_form);
  CHECK(one_e.terms == std::vector<std::string>{"1", "phi"});
  CHECK(one_e.note.find("grid too small") != std::string::npos);
  CHECK(one_e.coefficients[1] == Approx(1.0).margin(1e-9));

  const ClosureFit single = fit_closure_ratio({{0.3, 0.9, 0.97, 0.01}});
  CHECK(single.terms == std::vector<std::string>{"1"});
  CHECK(single.coefficients[0] == Approx(0.97));

  const ClosureFit none = fit_closure_ratio({{0.3, 0.9, NAN, 0.01}});
  CHECK(none.terms.empty());
  CHECK(std::isnan(none.evaluate(0.3, 0.9)));
}
