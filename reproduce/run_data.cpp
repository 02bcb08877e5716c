#include "reproduce/run_data.h"

#include <cmath>
#include <numeric>
#include <stdexcept>

#include "engine/run_file_schema.h"

namespace grainflow::reproduce {

ScalarSeries read_scalar(const RunFileReader& run, const std::string& observable, std::size_t component) {
  const ObservableSeries tau = run.observable(run_file::observable::collisions_per_particle);
  const ObservableSeries v = run.observable(observable);
  if (component >= v.components)
    throw RunFileError(observable + " has no component " + std::to_string(component));
  ScalarSeries s;
  const std::size_t rows = std::min(tau.rows(), v.rows());
  for (std::size_t r = 0; r < rows; ++r) {
    s.tau.push_back(tau.at(r));
    s.time.push_back(v.time[r]);
    s.value.push_back(v.at(r, component));
  }
  return s;
}

analysis::StripSeries read_strips(const RunFileReader& run) {
  namespace st = run_file::strips;
  if (!run.has_observable(st::number_density))
    throw RunFileError("'" + run.path() + "' has no strip profiles (only conduction runs record them)");
  analysis::StripSeries s;
  s.dimension = run.config().dimension;
  s.restitution = run.config().restitution;
  s.force = run.config().external_force;
  s.origin = std::stod(run.parameter("strips.origin"));
  s.width = std::stod(run.parameter("strips.width"));
  s.strips = static_cast<std::size_t>(std::stoul(run.parameter("strips.count")));
  s.tau = run.observable(run_file::observable::collisions_per_particle).value;
  auto load = [&](const char* name, std::vector<double>& out) {
    out = run.observable(name).value;
  };
  load(st::number_density, s.number_density);
  load(st::temperature, s.temperature);
  load(st::dissipation_rate, s.dissipation_rate);
  load(st::force_work, s.force_work);
  load(st::heat_flux_kinetic, s.heat_flux_kinetic);
  load(st::heat_flux_collisional, s.heat_flux_collisional);
  load(st::pressure_xx_kinetic, s.pressure_xx_kinetic);
  load(st::pressure_xx_collisional, s.pressure_xx_collisional);
  return s;
}

SeedMean seed_mean(const std::vector<double>& values) {
  SeedMean m;
  if (values.empty()) return m;
  m.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  if (values.size() > 1) {
    double ss = 0.0;
    for (double v : values) ss += (v - m.mean) * (v - m.mean);
    m.standard_error = std::sqrt(ss / static_cast<double>(values.size() - 1) / static_cast<double>(values.size()));
  }
  return m;
}

}  // namespace grainflow::reproduce
