#pragma once
// Axis ranges are resolved before plotting, not left to vtkChartXY's autoscaling, so that x
// bands and marker lines can span exactly the visible range and figures do not change when a band
// is added.
#include <vector>

#include "render/chart_spec.h"

namespace grainflow::render {

struct AxisRange {
  double min = 0.0;
  double max = 1.0;
};

/// The fixed range if both ends are given; otherwise the data range (values ≤ 0 ignored on a log
/// axis), for y padded by 4 % of the span, rounded outward to a 1-2-5 tick step (linear) or whole decades (log).
/// A given end always wins over the data. Degenerate or empty data gets a unit-wide range.
AxisRange resolve_axis_range(const AxisSpec& axis, const std::vector<double>& data, bool pad = true);

/// Tick positions of a linear axis: multiples of a 1-2-5 step (about six intervals) inside range.
std::vector<double> linear_ticks(const AxisRange& range);

/// Every x (or y) value that should be visible in a panel: series (with error bars), bands,
/// markers of the matching orientation.
std::vector<double> panel_extent_values(const Panel& panel, bool x_axis);

}  // namespace grainflow::render
