// Validation case 5 of physics.md §5 and issue 5: bounded conduction between thermal walls.
#include <catch2/catch.hpp>

#include <numeric>

#include <filesystem>

#include "analysis/conduction_profiles.h"
#include "analysis/kinetic_theory.h"
#include "engine/run_driver.h"
#include "engine/run_file_reader.h"
#include "reproduce/run_data.h"

using namespace grainflow;
namespace fs = std::filesystem;

namespace {

/// Runs the physics.md case-5 box (L_x = 2 L_y, T_c = 1) and analyses its strips.
analysis::ConductionProfiles run_conduction(const std::string& name, std::vector<std::string> sets) {
  std::vector<std::string> all = {"system.geometry=conduction", "conduction.aspect_ratio=2",
                                  "conduction.cold_temperature=1", "output.sample_interval=10",
                                  "conduction.strip_width=1", "system.seed=2"};
  all.insert(all.end(), sets.begin(), sets.end());
  RunOptions options;
  options.output = (fs::temp_directory_path() / ("grainflow_" + name + ".h5")).string();
  options.progress = false;
  execute_run(parse_config_text("", all), options);
  const auto profiles = analysis::analyse_conduction(reproduce::read_strips(RunFileReader(options.output)));
  fs::remove(options.output);
  return profiles;
}

}  // namespace

// Exact balances (physics.md §5.3) by the method of planes: without a force P_xx is uniform (1%),
// the wall fluxes equal the total dissipation (2%) and dq/dx = −Γ holds strip by strip (2%; the
// per-strip statistical error is ≈ 0.5% rms after 2500 collisions per particle of averaging).
// The temperature minimum lies inside the box, in the cold half, not at the wall.
TEST_CASE("conduction: momentum and energy balances close and T has an interior minimum", "[physics][conduction]") {
  const auto p = run_conduction("balance", {"system.particles=3056", "system.packing_fraction=0.1",
                                            "system.restitution=0.9", "conduction.hot_temperature=4",
                                            "run.collisions_per_particle=3000"});
  INFO("P_xx nonuniformity " << p.pressure_nonuniformity << ", strip energy residual " << p.energy_balance_error
                             << ", total " << p.total_energy_balance_error);
  CHECK(p.pressure_nonuniformity < 0.01);
  CHECK(p.total_energy_balance_error < 0.02);
  CHECK(p.energy_balance_error < 0.02);
  REQUIRE(p.temperature_minimum.has_value());
  const double x_min = p.temperature_minimum->position;
  CHECK(x_min > p.pressure_xx.position.front() + 2.0);
  CHECK(x_min < 0.5 * p.pressure_xx.position.back());
}

// With a body force, dP_xx/dx = nF (1%).
TEST_CASE("conduction with a body force: dP_xx/dx = n F", "[physics][conduction]") {
  const auto p = run_conduction("force", {"system.particles=3056", "system.packing_fraction=0.1",
                                          "system.restitution=0.9", "conduction.hot_temperature=4",
                                          "conduction.external_force=-0.015", "run.collisions_per_particle=1500"});
  INFO("momentum residual " << p.momentum_balance_error << ", nonuniformity " << p.pressure_nonuniformity);
  CHECK(p.pressure_nonuniformity < 0.01);
}

// Elastic control (physics.md case 5): e = 1, so q is constant and q = −κ∇T with κ the elastic
// Enskog conductivity at the local φ and T, within 10% (Sonine error ≈ 2.5%, MD against Enskog a few
// %, statistics). The fitted k is compared with κ averaged over the bulk, as a mean over 4 seeds:
// one run's k scatters more than the least-squares error says (±0.5–1.1%; the strips' errors are
// correlated by slow modes) and less than the block-jackknife error says (±4.7–8.9%; the blocks'
// fluxes are anticorrelated, flux_law_jackknife.h), so neither is used here. Measured over seeds
// 2–13 (2000 collisions per particle, T_h/T_c = 1.5, the transient cut by MSER on Σ n T):
// k = 0.977–1.102, mean 1.061 ± 0.010 = Enskog (1.046) + 1.4%, sd 3.3% per run. (With the transient
// kept, as before MSER looked at Σ n T, k was 5–12% higher, sd ≈ 4%.) With 4 seeds the mean's error
// is ≈ 1.7%, so 10% is ~5σ beyond the MD value. The elastic energy balance q(L) = q(0) is checked
// against its own statistical error (the wall fluxes' block errors): per run ~9% of q, i.e.
// noise-limited.
TEST_CASE("elastic conduction follows Fourier's law with the Enskog conductivity", "[physics][conduction]") {
  std::vector<double> fits, kappas;
  for (int seed = 2; seed <= 5; ++seed) {
    const auto p = run_conduction("elastic", {"system.particles=3056", "system.packing_fraction=0.1",
                                              "system.restitution=1", "conduction.hot_temperature=1.5",
                                              "run.collisions_per_particle=2000",
                                              "system.seed=" + std::to_string(seed)});
    double kappa = 0.0;
    int count = 0;
    for (std::size_t k = 1; k + 1 < p.bulk.size(); ++k) {
      if (!p.bulk[k]) continue;
      kappa += p.conductivity_gd99[k];
      ++count;
    }
    kappas.push_back(kappa / count);
    fits.push_back(p.flux_laws.fourier.conductivity);
    INFO("seed " << seed << ": k fitted " << fits.back() << " ± " << p.flux_laws.fourier.conductivity_error
                 << " (block jackknife; least squares ± " << p.flux_laws.fourier.conductivity_fit_error
                 << "), Enskog " << kappas.back() << "; q(L) − q(0) = " << p.total_energy_balance_error << " ± "
                 << p.total_energy_balance_sigma << " of q");
    CHECK(p.total_energy_balance_sigma < 0.25);  // the balance check below means something
    CHECK(p.total_energy_balance_error < 3.0 * p.total_energy_balance_sigma);
  }
  const double k_mean = std::accumulate(fits.begin(), fits.end(), 0.0) / fits.size();
  const double kappa_mean = std::accumulate(kappas.begin(), kappas.end(), 0.0) / kappas.size();
  double var = 0.0;
  for (double k : fits) var += (k - k_mean) * (k - k_mean) / (fits.size() - 1.0);
  INFO("mean k " << k_mean << " ± " << std::sqrt(var / fits.size()) << " (seed spread), Enskog " << kappa_mean);
  CHECK(k_mean == Approx(kappa_mean).epsilon(0.10));
}
