#pragma once
// Data-driven description of a journal-style figure: a grid of panels, each with axes, series,
// shaded bands and marker lines. Plain data, so recipes in reproduce/ can build it from tables and
// tests can build it by hand. Rendering lives in chart_renderer.h.
#include <optional>
#include <string>
#include <vector>

#include "render/color.h"

namespace grainflow::render {

enum class AxisScale { linear, log };

/// One axis. Without a fixed min/max the range is taken from the data and rounded outward to
/// ticks (whole decades on a log axis).
struct AxisSpec {
  std::string label;  ///< UTF-8, e.g. "collisions per particle τ"
  AxisScale scale = AxisScale::linear;
  std::optional<double> min;
  std::optional<double> max;
};

enum class MarkerStyle { none, circle, square, diamond, cross, plus };
enum class LineStyle { solid, dashed, dotted };

/// A curve and/or a set of markers, with optional symmetric y error bars.
struct Series {
  std::string label;            ///< legend entry; empty keeps the series out of the legend
  std::vector<double> x;
  std::vector<double> y;
  std::vector<double> y_error;  ///< empty, or one half-width per point (drawn as ± segments with caps)
  Color color = palette[0];
  bool line = true;             ///< connect the points
  LineStyle line_style = LineStyle::solid;
  double line_width = 1.5;      ///< points (1/72 inch)
  MarkerStyle marker = MarkerStyle::none;
  double marker_size = 5.0;     ///< points
};

/// Shading over x_min ≤ x ≤ x_max across the whole y range (e.g. a Knudsen layer next to a wall).
struct XBand {
  double x_min = 0.0;
  double x_max = 0.0;
  Color color = {150, 150, 150};
  double opacity = 0.3;        ///< 0–1
  std::string label;            ///< legend entry; empty keeps it out
};

/// Shading between two curves y_low(x) ≤ y ≤ y_high(x) (e.g. a kinetic-theory uncertainty band).
struct YBand {
  std::vector<double> x;
  std::vector<double> y_low;
  std::vector<double> y_high;
  Color color = {0, 114, 178};
  double opacity = 0.25;
  std::string label;
};

enum class Orientation { vertical, horizontal };

/// A straight line across the plot at x = position (vertical) or y = position (horizontal),
/// with optional annotation text beside it (e.g. the onset of clustering).
struct MarkerLine {
  Orientation orientation = Orientation::vertical;
  double position = 0.0;
  std::string text;
  Color color = {90, 90, 90};
  LineStyle line_style = LineStyle::dashed;
  double line_width = 1.0;      ///< points
};

enum class LegendPosition { top_right, top_left, bottom_right, bottom_left };

struct Panel {
  std::string title;
  AxisSpec x;
  AxisSpec y;
  std::vector<Series> series;
  std::vector<XBand> x_bands;
  std::vector<YBand> y_bands;
  std::vector<MarkerLine> markers;
  bool legend = true;
  LegendPosition legend_position = LegendPosition::top_right;
};

/// rows × columns panels, listed row by row from the top left.
struct ChartSpec {
  int rows = 1;
  int columns = 1;
  std::vector<Panel> panels;
  std::string font_file;        ///< empty: DejaVu Sans (needed for Greek letters)
  int font_size = 10;           ///< tick labels, points; titles and labels are scaled from it
};

/// Throws std::invalid_argument describing the first problem (panel count, series lengths,
/// non-positive data on a log axis, inverted ranges, ...).
void validate(const ChartSpec& spec);

}  // namespace grainflow::render
