#pragma once
// Haff-law analysis of a cooling series T(τ), τ = collisions per particle: a least-squares fit of
// ln T = a + sτ on an early window, and detection of the point where the measured T leaves the fit
// (instability onset: vortices and clusters slow the cooling, physics.md §2–§3).
#include <cstddef>
#include <optional>
#include <vector>

namespace grainflow::analysis {

/// Straight-line fit of ln T against τ.
struct HaffFit {
  double intercept = 0.0;                 ///< a = ln T(0) of the fitted line
  double slope = 0.0;                     ///< s = d ln T/dτ (theory: haff_slope in kinetic_theory.h)
  double intercept_standard_error = 0.0;  ///< from the scatter of ln T about the line
  double slope_standard_error = 0.0;      ///< 0 for fit_haff_fixed_slope (slope imposed)
  double residual_rms = 0.0;              ///< √(RSS/(n − p)): noise level of ln T, used by the onset error
  std::size_t point_count = 0;
  double window_begin = 0.0;              ///< τ_min of the fit window
  double window_end = 0.0;                ///< τ_max of the fit window
};

/// Least-squares fit of ln T = a + sτ using the points with τ_min ≤ τ ≤ τ_max. The standard errors
/// assume independent residuals (successive samples of one run are correlated, so treat them as
/// lower bounds, or compare seeds). Requires tau, temperature of equal length, T > 0, and ≥ 3 points
/// in the window.
HaffFit fit_haff(const std::vector<double>& tau, const std::vector<double>& temperature, double tau_min,
                 double tau_max);

/// Same, but with the slope fixed to a theoretical value (e.g. haff_slope(3, e)); only the
/// intercept is fitted (mean of ln T − sτ over the window). Requires ≥ 2 points in the window.
HaffFit fit_haff_fixed_slope(const std::vector<double>& tau, const std::vector<double>& temperature,
                             double tau_min, double tau_max, double slope);

/// Which departures from the fit count.
enum class DeviationDirection {
  above,   ///< ln T − fit > δ only (the HCS instability slows cooling: T rises above Haff)
  either,  ///< |ln T − fit| > δ
};

/// Default onset threshold δ on ln T − fit: 0.05, i.e. T differs from the Haff line by ≈ 5%. This is
/// the ±5% band of validation case 2 (physics.md §2.3) inside which the early curve must stay.
inline constexpr double default_onset_threshold = 0.05;

/// Default persistence span in τ: the deviation must stay beyond δ for 5 collisions per particle, a
/// span long compared with the sampling interval but short compared with the instability growth
/// time 1/(2s⊥ζ0/ω) ≳ 30 collisions per particle, so noise spikes are rejected without delaying the
/// onset.
inline constexpr double default_persistence_span = 5.0;

/// Options of detect_haff_onset.
struct HaffOnsetOptions {
  double threshold = default_onset_threshold;  ///< δ > 0
  /// The deviation must exceed δ at every sample in [τ_on, τ_on + span]; the series must extend to
  /// τ_on + span. Use +infinity for "for the rest of the series".
  double persistence_span = default_persistence_span;
  DeviationDirection direction = DeviationDirection::above;
};

/// A detected departure from Haff's law.
struct HaffOnset {
  double tau = 0.0;          ///< τ_on: first sample after the window with persistent |dev| > δ
  std::size_t index = 0;     ///< sample index of τ_on
  double tau_lower = 0.0;    ///< first persistent crossing of δ/2 (≤ τ_on)
  double tau_upper = 0.0;    ///< first persistent crossing of 2δ (≥ τ_on); last τ if never reached
  bool upper_reached = false;  ///< whether 2δ was actually crossed persistently
  /// τ where a straight line through the deviation between the δ/2 and 2δ crossings extrapolates
  /// to zero: the estimated break point τ_b where the slope changed (deviation grows ∝ τ − τ_b).
  std::optional<double> break_tau;
  /// Noise-based uncertainty of τ_on: residual_rms of the fit divided by the local growth rate of the
  /// deviation, d(dev)/dτ, estimated between the δ/2 and 2δ crossings.
  std::optional<double> noise_uncertainty;
};

/// Deviation ln T_i − (a + sτ_i) of each sample from a fit.
std::vector<double> haff_deviation(const std::vector<double>& tau, const std::vector<double>& temperature,
                                   const HaffFit& fit);

/// First τ after the fit window where the deviation from the fit exceeds δ persistently (see
/// HaffOnsetOptions), with a bracket [τ(δ/2), τ(2δ)] as its uncertainty range. Empty if the series
/// never departs. Requires tau increasing.
std::optional<HaffOnset> detect_haff_onset(const std::vector<double>& tau, const std::vector<double>& temperature,
                                           const HaffFit& fit, const HaffOnsetOptions& options = {});

}  // namespace grainflow::analysis
