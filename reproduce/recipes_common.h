#pragma once
// Small pieces every recipe uses: run specifications for the three geometries, chart series,
// number formatting.
#include <string>
#include <vector>

#include "engine/run_file_schema.h"
#include "render/chart_spec.h"
#include "reproduce/recipe.h"

namespace grainflow::reproduce {

RunSpec hcs_run(const std::string& figure, int particles, double phi, double restitution, int seed,
                double collisions_per_particle, double sample_interval, double snapshot_interval, int dimension = 3);
RunSpec shear_run(const std::string& figure, int particles, double phi, double restitution, int seed,
                  double collisions_per_particle, double sample_interval, double snapshot_interval, int dimension = 3);
/// Physics.md validation case 5 geometry: L_x = 2 L_y, T_c = 1, T_h = 4 unless changed.
RunSpec conduction_run(const std::string& figure, int particles, double phi, double restitution, double force,
                       int seed, double collisions_per_particle, double sample_interval, int dimension = 3);

render::Series line_series(const std::string& label, std::vector<double> x, std::vector<double> y, render::Color c);
render::Series marker_series(const std::string& label, std::vector<double> x, std::vector<double> y,
                             std::vector<double> y_error, render::Color c,
                             render::MarkerStyle m = render::MarkerStyle::circle);

/// value with `digits` significant digits.
std::string format(double value, int digits);

Recipe fig1_recipe();
Recipe fig2_recipe();
Recipe fig3_recipe();
Recipe fig4_recipe();
Recipe fig5_recipe();
Recipe fig6_recipe();
Recipe fig7_recipe();

}  // namespace grainflow::reproduce
