#include "render/chart_spec.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace grainflow::render {
namespace {

[[noreturn]] void fail(std::size_t panel, const std::string& what) {
  throw std::invalid_argument("chart panel " + std::to_string(panel) + ": " + what);
}

void check_axis(std::size_t panel, const char* name, const AxisSpec& axis) {
  if (axis.min && axis.max && !(*axis.min < *axis.max)) fail(panel, std::string(name) + " axis min must be < max");
  if (axis.scale == AxisScale::log && ((axis.min && *axis.min <= 0.0) || (axis.max && *axis.max <= 0.0))) {
    fail(panel, std::string(name) + " log axis range must be positive");
  }
}

void check_finite(std::size_t panel, const std::string& what, const std::vector<double>& values) {
  for (double v : values) {
    if (!std::isfinite(v)) fail(panel, what + " contains a non-finite value");
  }
}

}  // namespace

void validate(const ChartSpec& spec) {
  if (spec.rows < 1 || spec.columns < 1) throw std::invalid_argument("chart grid must have at least one row and column");
  if (spec.panels.size() != static_cast<std::size_t>(spec.rows) * static_cast<std::size_t>(spec.columns)) {
    throw std::invalid_argument("chart has " + std::to_string(spec.panels.size()) + " panels for a " +
                                std::to_string(spec.rows) + "x" + std::to_string(spec.columns) + " grid");
  }
  if (spec.font_size < 4) throw std::invalid_argument("chart font_size must be at least 4 points");
  for (std::size_t p = 0; p < spec.panels.size(); ++p) {
    const Panel& panel = spec.panels[p];
    check_axis(p, "x", panel.x);
    check_axis(p, "y", panel.y);
    for (const Series& s : panel.series) {
      const std::string name = "series '" + s.label + "'";
      if (s.x.size() != s.y.size()) fail(p, name + " has " + std::to_string(s.x.size()) + " x and " + std::to_string(s.y.size()) + " y values");
      if (!s.y_error.empty() && s.y_error.size() != s.y.size()) fail(p, name + " y_error length differs from y");
      if (s.x.empty()) fail(p, name + " is empty");
      if (!s.line && s.marker == MarkerStyle::none) fail(p, name + " has neither line nor marker");
      check_finite(p, name + " x", s.x);
      check_finite(p, name + " y", s.y);
      check_finite(p, name + " y_error", s.y_error);
      for (double e : s.y_error) {
        if (e < 0.0) fail(p, name + " has a negative error bar");
      }
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (panel.x.scale == AxisScale::log && s.x[i] <= 0.0) fail(p, name + " has x <= 0 on a log axis");
        if (panel.y.scale == AxisScale::log && s.y[i] <= 0.0) fail(p, name + " has y <= 0 on a log axis");
      }
    }
    for (const XBand& band : panel.x_bands) {
      if (!(band.x_min < band.x_max)) fail(p, "x band needs x_min < x_max");
    }
    for (const YBand& band : panel.y_bands) {
      if (band.x.size() != band.y_low.size() || band.x.size() != band.y_high.size() || band.x.size() < 2) {
        fail(p, "y band needs at least two points and equal x, y_low, y_high lengths");
      }
      check_finite(p, "y band", band.x);
      check_finite(p, "y band", band.y_low);
      check_finite(p, "y band", band.y_high);
    }
    for (const MarkerLine& marker : panel.markers) {
      if (!std::isfinite(marker.position)) fail(p, "marker line position is not finite");
    }
  }
}

}  // namespace grainflow::render
