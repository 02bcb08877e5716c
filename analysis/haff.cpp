#include "analysis/haff.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "analysis/argument_checks.h"
#include "analysis/statistics.h"

namespace grainflow::analysis {
namespace {

/// Fewest points for a two-parameter fit with a scatter estimate.
constexpr std::size_t minimum_fit_points = 3;

void check_series(const std::vector<double>& tau, const std::vector<double>& temperature) {
  detail::require_same_size(tau.size(), temperature.size(), "tau", "temperature");
  for (double t : temperature) detail::require_positive(t, "temperature[i]");
  for (std::size_t i = 1; i < tau.size(); ++i) {
    if (!(tau[i] > tau[i - 1])) {
      throw std::invalid_argument("tau must be strictly increasing; violated at index " + std::to_string(i));
    }
  }
}

void check_window(double tau_min, double tau_max) {
  if (!(tau_max > tau_min)) {
    throw std::invalid_argument("tau_max must be > tau_min, got [" + std::to_string(tau_min) + ", " +
                                std::to_string(tau_max) + "]");
  }
}

std::vector<std::size_t> window_indices(const std::vector<double>& tau, double tau_min, double tau_max) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < tau.size(); ++i) {
    if (tau[i] >= tau_min && tau[i] <= tau_max) idx.push_back(i);
  }
  return idx;
}

/// First index i ≥ start whose deviation exceeds `level` at every sample within the persistence span.
std::optional<std::size_t> first_persistent_crossing(const std::vector<double>& tau, const std::vector<double>& dev,
                                                     std::size_t start, double level, double span) {
  std::size_t i = start;
  while (i < tau.size()) {
    if (!(dev[i] > level)) {
      ++i;
      continue;
    }
    const double span_end = tau[i] + span;
    std::size_t j = i;
    while (j < tau.size() && tau[j] <= span_end && dev[j] > level) ++j;
    const bool reached_end = j == tau.size();
    const bool span_covered =
        std::isinf(span) ? reached_end : (reached_end ? tau.back() >= span_end : tau[j] > span_end);
    if (span_covered) return i;
    if (reached_end) return std::nullopt;  // series ends before the span is confirmed
    i = j + 1;  // every start in (i, j] would also contain the failing sample j
  }
  return std::nullopt;
}

}  // namespace

HaffFit fit_haff(const std::vector<double>& tau, const std::vector<double>& temperature, double tau_min,
                 double tau_max) {
  check_series(tau, temperature);
  check_window(tau_min, tau_max);
  const std::vector<std::size_t> idx = window_indices(tau, tau_min, tau_max);
  detail::require_min_size(idx.size(), minimum_fit_points, "samples in the fit window [tau_min, tau_max]");
  Eigen::MatrixXd x(idx.size(), 2);
  Eigen::VectorXd y(idx.size());
  for (std::size_t k = 0; k < idx.size(); ++k) {
    x(k, 0) = 1.0;
    x(k, 1) = tau[idx[k]];
    y[k] = std::log(temperature[idx[k]]);
  }
  const LinearFit lf = least_squares(x, y);
  HaffFit fit;
  fit.intercept = lf.coefficients[0];
  fit.slope = lf.coefficients[1];
  fit.intercept_standard_error = std::sqrt(lf.covariance(0, 0));
  fit.slope_standard_error = std::sqrt(lf.covariance(1, 1));
  fit.residual_rms = std::sqrt(lf.residual_sum_of_squares / static_cast<double>(idx.size() - 2));
  fit.point_count = idx.size();
  fit.window_begin = tau_min;
  fit.window_end = tau_max;
  return fit;
}

HaffFit fit_haff_fixed_slope(const std::vector<double>& tau, const std::vector<double>& temperature,
                             double tau_min, double tau_max, double slope) {
  check_series(tau, temperature);
  check_window(tau_min, tau_max);
  if (!std::isfinite(slope)) throw std::invalid_argument("slope must be finite");
  const std::vector<std::size_t> idx = window_indices(tau, tau_min, tau_max);
  detail::require_min_size(idx.size(), 2, "samples in the fit window [tau_min, tau_max]");
  double sum = 0.0;
  for (std::size_t i : idx) sum += std::log(temperature[i]) - slope * tau[i];
  const double n = static_cast<double>(idx.size());
  const double intercept = sum / n;
  double ss = 0.0;
  for (std::size_t i : idx) {
    const double r = std::log(temperature[i]) - slope * tau[i] - intercept;
    ss += r * r;
  }
  HaffFit fit;
  fit.intercept = intercept;
  fit.slope = slope;
  fit.residual_rms = std::sqrt(ss / (n - 1.0));
  fit.intercept_standard_error = fit.residual_rms / std::sqrt(n);
  fit.slope_standard_error = 0.0;
  fit.point_count = idx.size();
  fit.window_begin = tau_min;
  fit.window_end = tau_max;
  return fit;
}

std::vector<double> haff_deviation(const std::vector<double>& tau, const std::vector<double>& temperature,
                                   const HaffFit& fit) {
  check_series(tau, temperature);
  std::vector<double> dev(tau.size());
  for (std::size_t i = 0; i < tau.size(); ++i) {
    dev[i] = std::log(temperature[i]) - (fit.intercept + fit.slope * tau[i]);
  }
  return dev;
}

std::optional<HaffOnset> detect_haff_onset(const std::vector<double>& tau, const std::vector<double>& temperature,
                                           const HaffFit& fit, const HaffOnsetOptions& options) {
  detail::require_positive(options.threshold, "options.threshold");
  if (!(options.persistence_span >= 0.0)) {
    throw std::invalid_argument("options.persistence_span must be >= 0 (or +infinity), got " +
                                std::to_string(options.persistence_span));
  }
  std::vector<double> dev = haff_deviation(tau, temperature, fit);
  if (options.direction == DeviationDirection::either) {
    for (double& d : dev) d = std::abs(d);
  }
  std::size_t start = 0;
  while (start < tau.size() && tau[start] <= fit.window_end) ++start;
  const double delta = options.threshold;
  const auto on = first_persistent_crossing(tau, dev, start, delta, options.persistence_span);
  if (!on) return std::nullopt;

  HaffOnset onset;
  onset.index = *on;
  onset.tau = tau[*on];
  const auto lower = first_persistent_crossing(tau, dev, start, 0.5 * delta, options.persistence_span);
  const std::size_t lower_index = lower ? std::min(*lower, *on) : *on;
  onset.tau_lower = tau[lower_index];
  const auto upper = first_persistent_crossing(tau, dev, *on, 2.0 * delta, options.persistence_span);
  onset.upper_reached = upper.has_value();
  const std::size_t upper_index = upper ? *upper : tau.size() - 1;
  onset.tau_upper = tau[upper_index];

  // The deviation grows roughly linearly after the break (the slope changed): fit dev = c(τ − τ_b)
  // over the bracket to extrapolate τ_b and the local growth rate c.
  if (upper_index > lower_index) {
    const std::size_t count = upper_index - lower_index + 1;
    Eigen::MatrixXd x(count, 2);
    Eigen::VectorXd y(count);
    for (std::size_t k = 0; k < count; ++k) {
      x(k, 0) = 1.0;
      x(k, 1) = tau[lower_index + k];
      y[k] = dev[lower_index + k];
    }
    const LinearFit lf = least_squares(x, y);
    const double rate = lf.coefficients[1];
    if (rate > 0.0) {
      onset.break_tau = -lf.coefficients[0] / rate;
      onset.noise_uncertainty = fit.residual_rms / rate;
    }
  }
  return onset;
}

}  // namespace grainflow::analysis
