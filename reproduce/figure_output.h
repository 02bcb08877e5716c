#pragma once
// What every figure writes beside its picture: the plotted numbers as CSV and a provenance
// sidecar (version, configurations, seeds, quality, wall time, checks) as JSON.
#include <string>
#include <vector>

#include "render/chart_renderer.h"
#include "reproduce/recipe.h"

namespace grainflow::reproduce {

/// A CSV table: header names (with units) and columns of equal length (NaN written as empty).
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> columns;
  void add(const std::string& name, std::vector<double> values);
};
void write_csv(const Table& table, const std::string& path);

/// Renders a chart to <dir>/<stem>.png, .svg and .pdf; returns the paths written.
std::vector<std::string> write_chart(const render::ChartSpec& chart, const FigureContext& ctx, const std::string& stem,
                                     int width = 1500, int height = 1050);

/// Writes <dir>/<name>.provenance.json.
void write_provenance(const std::string& path, const std::string& figure, Quality quality,
                      const std::vector<RunSpec>& runs, const FigureResult& result, double wall_seconds);

/// Check helpers: "measured 0.0903 vs expected 0.0921 ± 3%".
Check check_close(const std::string& name, double measured, double expected, double relative_tolerance);
Check check_true(const std::string& name, bool condition, const std::string& detail);

}  // namespace grainflow::reproduce
