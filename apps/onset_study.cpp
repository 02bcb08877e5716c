#include "apps/onset_study.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "analysis/statistics.h"
#include "engine/number_text.h"
#include "engine/run_driver.h"
#include "engine/run_file_reader.h"

namespace grainflow::cli {
namespace {

constexpr double pi = 3.14159265358979323846;

std::string number(double v) { return shortest_text(v); }

std::string run_file_path(const OnsetOptions& o, std::int64_t particles, std::uint64_t seed) {
  return (std::filesystem::path(o.output_directory) / "runs" /
          ("N" + std::to_string(particles) + "_seed" + std::to_string(seed) + ".h5"))
      .string();
}

/// Slope of ln(relative energy) against τ over [start, first frame above saturation]; needs ≥ 3 frames.
std::optional<double> growth_rate(const std::vector<double>& tau, const std::vector<double>& energy,
                                  double saturation) {
  std::vector<double> x, y;
  for (std::size_t i = 0; i < tau.size(); ++i) {
    if (tau[i] < default_growth_fit_start || !(energy[i] > 0.0)) continue;
    x.push_back(tau[i]);
    y.push_back(std::log(energy[i]));
    if (energy[i] > saturation) break;
  }
  if (x.size() < 3) return std::nullopt;
  Eigen::MatrixXd design(x.size(), 2);
  Eigen::VectorXd obs(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    design(static_cast<Eigen::Index>(i), 0) = 1.0;
    design(static_cast<Eigen::Index>(i), 1) = x[i];
    obs[static_cast<Eigen::Index>(i)] = y[i];
  }
  return analysis::least_squares(design, obs).coefficients[1];
}

}  // namespace

double box_length(int dimension, std::int64_t particles, double packing_fraction) {
  const double volume_per_particle = dimension == 3 ? pi / 6.0 : pi / 4.0;
  return std::pow(static_cast<double>(particles) * volume_per_particle / packing_fraction, 1.0 / dimension);
}

RunConfig onset_run_config(const OnsetOptions& o, std::int64_t particles, std::uint64_t seed) {
  const std::vector<std::string> overrides{
      "system.geometry=hcs",
      "system.dimension=" + std::to_string(o.dimension),
      "system.particles=" + std::to_string(particles),
      "system.packing_fraction=" + number(o.packing_fraction),
      "system.restitution=" + number(o.restitution),
      "system.seed=" + std::to_string(seed),
      "run.collisions_per_particle=" + number(o.collisions_per_particle),
      "output.sample_interval=" + number(o.sample_interval),
      "output.snapshot_interval=" + number(o.snapshot_interval),
      "collision.tc_time=" + number(o.tc_time),
      "output.file=" + run_file_path(o, particles, seed),
  };
  return parse_config_text("", overrides);
}

OnsetRun run_one(const OnsetOptions& o, std::int64_t particles, std::uint64_t seed) {
  OnsetRun r;
  r.particles = particles;
  r.seed = seed;
  r.box_length = box_length(o.dimension, particles, o.packing_fraction);
  r.run_file = run_file_path(o, particles, seed);
  const auto start = std::chrono::steady_clock::now();
  try {
    const RunConfig config = onset_run_config(o, particles, seed);
    RunOptions run_options;
    run_options.output = r.run_file;
    run_options.progress = false;
    const RunSummary summary = execute_run(config, run_options);
    r.collapsed = summary.collapsed;
    r.tau_reached = summary.collisions_per_particle;
    {
      const RunFileReader run(r.run_file);
      const HaffAnalysis haff = analyze_haff(run, o.haff);
      r.slope_fit = haff.fit.slope;
      r.onset = haff.onset;
      const std::vector<double> dev = analysis::haff_deviation(haff.tau, haff.temperature, haff.fit);
      for (std::size_t i = 0; i < dev.size(); ++i)
        if (haff.tau[i] > haff.fit.window_end) r.max_deviation = std::max(r.max_deviation, dev[i]);

      std::vector<double> tau, energy_mean, energy_max;
      r.frames = run.frame_count();
      for (std::size_t k = 0; k < run.frame_count(); ++k) {
        const Frame frame = run.frame(k);
        const FrameDiagnostics d = diagnose_frame(frame, o.frames);
        tau.push_back(d.tau);
        energy_mean.push_back(d.modes.mean_relative_energy);
        energy_max.push_back(d.transverse_energy_max);
        r.max_transverse_energy = std::max(r.max_transverse_energy, d.transverse_energy_max);
        if (d.clusters.cluster_count > 0 && !r.cluster_tau) r.cluster_tau = d.tau;
        r.max_largest_cluster_fraction = std::max(r.max_largest_cluster_fraction, d.clusters.largest_cluster_fraction);
        r.max_structure_factor = std::max(r.max_structure_factor, d.structure_factor_max);
        r.max_flow_energy_fraction = std::max(r.max_flow_energy_fraction, d.flow_energy_fraction);
      }
      if (const auto k = first_sustained_exceedance(energy_max, o.vortex_threshold)) r.vortex_tau = tau[*k];
      r.transverse_growth = growth_rate(tau, energy_mean, growth_saturation_fraction * static_cast<double>(particles));
    }
    if (!o.keep_runs) std::filesystem::remove(r.run_file);
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

std::vector<OnsetRun> run_onset_study(const OnsetOptions& o,
                                      void (*on_finished)(const OnsetRun&, std::size_t, std::size_t)) {
  struct Job {
    std::int64_t particles;
    std::uint64_t seed;
  };
  std::vector<Job> jobs;
  // Largest systems first, so the longest runs do not end up alone at the tail of the queue.
  std::vector<std::int64_t> sizes = o.sizes;
  std::sort(sizes.begin(), sizes.end(), std::greater<>());
  for (std::int64_t n : sizes)
    for (int s = 0; s < o.seeds; ++s) jobs.push_back({n, o.first_seed + static_cast<std::uint64_t>(s)});
  std::filesystem::create_directories(std::filesystem::path(o.output_directory) / "runs");

  std::vector<OnsetRun> results(jobs.size());
  std::atomic<std::size_t> next{0};
  std::size_t finished = 0;
  std::mutex report;
  auto worker = [&] {
    for (std::size_t i = next++; i < jobs.size(); i = next++) {
      results[i] = run_one(o, jobs[i].particles, jobs[i].seed);
      const std::lock_guard<std::mutex> lock(report);
      ++finished;
      if (on_finished) on_finished(results[i], finished, jobs.size());
    }
  };
  const int threads = std::max(1, std::min<int>(o.jobs, static_cast<int>(jobs.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (!o.keep_runs) {
    std::error_code ec;
    std::filesystem::remove(std::filesystem::path(o.output_directory) / "runs", ec);  // only if empty
  }
  // Report in increasing size, then seed.
  std::sort(results.begin(), results.end(), [](const OnsetRun& a, const OnsetRun& b) {
    return a.particles != b.particles ? a.particles < b.particles : a.seed < b.seed;
  });
  return results;
}

}  // namespace grainflow::cli
