#include "reproduce/conduction_figures.h"

#include "engine/run_file_reader.h"
#include "reproduce/figure_output.h"
#include "reproduce/recipes_common.h"
#include "reproduce/run_data.h"

namespace grainflow::reproduce {

RunSpec conduction_spec(const std::string& figure, double force, Quality q) {
  return conduction_run(figure, conduction_particles, conduction_phi, conduction_restitution, force, 1,
                        q == Quality::quick ? 2500 : 20000, q == Quality::quick ? 10.0 : 20.0);
}

analysis::ConductionProfiles conduction_profiles(const FigureContext& ctx, const RunSpec& run) {
  return analysis::analyse_conduction(read_strips(RunFileReader(ctx.run_file(run))));
}

std::vector<render::XBand> knudsen_bands(const analysis::ConductionProfiles& p) {
  std::vector<render::XBand> bands;
  const auto& x = p.number_density.position;
  const double half = 0.5 * p.strip_width;
  std::size_t k = 0;
  while (k < x.size() && !p.bulk[k]) ++k;
  render::XBand low;
  low.x_min = x.front() - half;
  low.x_max = k < x.size() ? x[k] - half : x.back() + half;
  low.label = "Knudsen layers (2.5 λ)";
  bands.push_back(low);
  std::size_t j = x.size();
  while (j > 0 && !p.bulk[j - 1]) --j;
  render::XBand high;
  high.x_min = j < x.size() ? x[j] - half : x.back() + half;
  high.x_max = x.back() + half;
  bands.push_back(high);
  return bands;
}

render::Panel profile_panel(const std::string& title, const std::string& ylabel, const analysis::Profile& profile,
                            const analysis::ConductionProfiles& all, render::Color colour) {
  render::Panel panel;
  panel.title = title;
  panel.x = {"x / σ", render::AxisScale::linear, 0.0, all.pressure_xx.position.back() + 0.5};
  panel.y = {ylabel, render::AxisScale::linear, std::nullopt, std::nullopt};
  panel.series.push_back(marker_series("MD", profile.position, profile.value, profile.standard_error, colour));
  panel.series.back().marker_size = 3.5;
  panel.x_bands = knudsen_bands(all);
  panel.legend = false;
  return panel;
}

void write_profile_csv(const analysis::ConductionProfiles& p, const std::string& path) {
  Table t;
  const std::size_t n = p.number_density.value.size();
  std::vector<double> bulk(n), p_centre(n);
  for (std::size_t k = 0; k < n; ++k) {
    bulk[k] = p.bulk[k] ? 1.0 : 0.0;
    p_centre[k] = 0.5 * (p.pressure_xx.value[k] + p.pressure_xx.value[k + 1]);
  }
  t.add("x_sigma", p.number_density.position);
  t.add("number_density", p.number_density.value);
  t.add("number_density_se", p.number_density.standard_error);
  t.add("temperature", p.temperature.value);
  t.add("temperature_se", p.temperature.standard_error);
  t.add("heat_flux", p.heat_flux.value);
  t.add("heat_flux_se", p.heat_flux.standard_error);
  t.add("heat_flux_navier_stokes_gd99", p.heat_flux_navier_stokes.value);
  t.add("pressure_xx", p_centre);
  t.add("dissipation_rate", p.dissipation_rate.value);
  t.add("mean_free_path", p.mean_free_path);
  t.add("bulk", bulk);
  t.add("kappa_gd99", p.conductivity_gd99);
  t.add("mu_gd99", p.diffusive_heat_gd99);
  write_csv(t, path);
}

}  // namespace grainflow::reproduce
