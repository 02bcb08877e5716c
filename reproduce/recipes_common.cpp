#include "reproduce/recipes_common.h"

#include <cstdio>

namespace grainflow::reproduce {
namespace {
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}
std::vector<std::string> common(const std::string& geometry, int particles, double phi, double e, int seed,
                                double cpp, double sample, int dimension) {
  return {"system.geometry=" + geometry,
          "system.dimension=" + std::to_string(dimension),
          "system.particles=" + std::to_string(particles),
          "system.packing_fraction=" + num(phi),
          "system.restitution=" + num(e),
          "system.seed=" + std::to_string(seed),
          "run.collisions_per_particle=" + num(cpp),
          "output.sample_interval=" + num(sample)};
}
}  // namespace

RunSpec hcs_run(const std::string& figure, int particles, double phi, double restitution, int seed,
                double collisions_per_particle, double sample_interval, double snapshot_interval, int dimension) {
  RunSpec r{figure, "N=" + std::to_string(particles) + " seed=" + std::to_string(seed),
            common("hcs", particles, phi, restitution, seed, collisions_per_particle, sample_interval, dimension)};
  r.settings.push_back("output.snapshot_interval=" + num(snapshot_interval));
  return r;
}

RunSpec shear_run(const std::string& figure, int particles, double phi, double restitution, int seed,
                  double collisions_per_particle, double sample_interval, double snapshot_interval, int dimension) {
  RunSpec r{figure, "N=" + std::to_string(particles) + " seed=" + std::to_string(seed),
            common("shear", particles, phi, restitution, seed, collisions_per_particle, sample_interval, dimension)};
  r.settings.push_back("output.snapshot_interval=" + num(snapshot_interval));
  r.settings.push_back("shear.rate=1");
  return r;
}

RunSpec conduction_run(const std::string& figure, int particles, double phi, double restitution, double force,
                       int seed, double collisions_per_particle, double sample_interval, int dimension) {
  RunSpec r{figure, "N=" + std::to_string(particles) + " F=" + num(force) + " seed=" + std::to_string(seed),
            common("conduction", particles, phi, restitution, seed, collisions_per_particle, sample_interval,
                   dimension)};
  for (const char* s : {"conduction.cold_temperature=1", "conduction.hot_temperature=4", "conduction.aspect_ratio=2",
                        "conduction.strip_width=1", "output.snapshot_interval=0"})
    r.settings.push_back(s);
  r.settings.push_back("conduction.external_force=" + num(force));
  return r;
}

render::Series line_series(const std::string& label, std::vector<double> x, std::vector<double> y, render::Color c) {
  render::Series s;
  s.label = label;
  s.x = std::move(x);
  s.y = std::move(y);
  s.color = c;
  s.line_width = 1.8;
  return s;
}

render::Series marker_series(const std::string& label, std::vector<double> x, std::vector<double> y,
                             std::vector<double> y_error, render::Color c, render::MarkerStyle m) {
  render::Series s = line_series(label, std::move(x), std::move(y), c);
  s.y_error = std::move(y_error);
  s.line = false;
  s.marker = m;
  s.marker_size = 6.0;
  return s;
}

std::string format(double value, int digits) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*g", digits, value);
  return b;
}

const std::vector<Recipe>& recipes() {
  static const std::vector<Recipe> all = {fig1_recipe(), fig2_recipe(), fig3_recipe(), fig4_recipe(),
                                          fig5_recipe(), fig6_recipe(), fig7_recipe()};
  return all;
}

}  // namespace grainflow::reproduce
