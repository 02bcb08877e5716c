// Determinism: the same configuration and seed give byte-identical datasets (every geometry), the
// event-order assertion mode (run.check_event_order) checks without changing the trajectory, and
// no output key (samples, snapshots, checkpoints, relabelling) changes it either.
#include <catch2/catch.hpp>

#include <filesystem>

#include "engine/run_driver.h"
#include "engine/run_file_reader.h"
#include "engine/run_file_schema.h"
#include "tests/engine/reliability_support.h"

using namespace grainflow;
using namespace grainflow::reliability;
namespace fs = std::filesystem;

TEST_CASE("same configuration and seed give byte-identical datasets, event-order checking on or off",
          "[unit][reliability]") {
  const fs::path dir = scratch("determinism");
  for (const std::string geometry : {"hcs", "shear", "conduction"}) {
    INFO(geometry);
    auto config = [&](bool check) {
      return parse_config_text("", {"system.geometry=" + geometry, "system.particles=150",
                                    "system.packing_fraction=0.2", "run.collisions_per_particle=40",
                                    "output.snapshot_interval=20", std::string("run.check_event_order=") +
                                                                         (check ? "true" : "false")});
    };
    RunOptions opt;
    opt.progress = false;
    opt.output = (dir / (geometry + "1.h5")).string();
    execute_run(config(false), opt);
    opt.output = (dir / (geometry + "2.h5")).string();
    execute_run(config(false), opt);
    opt.output = (dir / (geometry + "3.h5")).string();
    execute_run(config(true), opt);
    CHECK(differing_datasets((dir / (geometry + "1.h5")).string(), (dir / (geometry + "2.h5")).string()).empty());
    // the configuration dataset records the key; everything else must match
    auto diff = differing_datasets((dir / (geometry + "1.h5")).string(), (dir / (geometry + "3.h5")).string());
    CHECK(diff == std::vector<std::string>{"/parameters/config"});
  }
  fs::remove_all(dir);
}


namespace {

/// The last snapshot of a run file: time, τ, positions and velocities by particle label.
struct FinalState {
  double time = 0.0, tau = 0.0;
  std::vector<double> positions, velocities;
  bool operator==(const FinalState& o) const {
    return time == o.time && tau == o.tau && positions == o.positions && velocities == o.velocities;
  }
};

FinalState final_state(const std::string& path) {
  const RunFileReader r(path);
  const Frame f = r.frame(r.frame_count() - 1);
  return {f.time, f.collisions_per_particle, f.positions, f.velocities};
}

}  // namespace

TEST_CASE("observing a run never changes it: samples, snapshots, checkpoints and relabelling",
          "[unit][reliability]") {
  // The same seed with different output keys must end in the same state, bit for bit: the samples
  // read the particles through an extrapolating view, a checkpoint reads the event table as it is,
  // a relabelling moves records with their clocks. (Before, a sample synchronised every particle:
  // sample_interval 2 instead of 1 changed T(τ = 300) of an HCS run by 59%.)
  const fs::path dir = scratch("observation");
  const std::vector<std::vector<std::string>> systems{
      {"system.geometry=hcs", "system.restitution=0.8"},
      {"system.geometry=hcs", "system.dimension=2", "system.packing_fraction=0.4"},
      {"system.geometry=shear", "system.restitution=0.9"},
      {"system.geometry=shear", "system.dimension=2", "system.restitution=0.9"},
      {"system.geometry=conduction", "system.packing_fraction=0.1", "conduction.external_force=-0.02"},
  };
  const std::vector<std::vector<std::string>> outputs{
      {"output.sample_interval=1", "run.checkpoint_wall_seconds=0"},
      {"output.sample_interval=2", "output.snapshot_interval=10", "run.checkpoint_interval=5",
       "run.checkpoint_wall_seconds=0"},
      {"output.sample_interval=0.5", "run.checkpoint_wall_seconds=1e-9", "run.relabel_interval=7"},
  };
  for (const auto& system : systems) {
    std::string name;
    for (const auto& s : system) name += s + " ";
    INFO(name);
    std::vector<FinalState> ends;
    std::vector<std::vector<double>> temperature;
    for (std::size_t k = 0; k < outputs.size(); ++k) {
      std::vector<std::string> sets{"system.particles=300", "run.collisions_per_particle=60", "system.seed=3"};
      sets.insert(sets.end(), system.begin(), system.end());
      sets.insert(sets.end(), outputs[k].begin(), outputs[k].end());
      RunOptions opt;
      opt.progress = false;
      opt.output = (dir / ("run" + std::to_string(k) + ".h5")).string();
      execute_run(parse_config_text("", sets), opt);
      ends.push_back(final_state(opt.output));
      temperature.push_back(RunFileReader(opt.output).observable(run_file::observable::temperature).value);
    }
    CHECK(ends[1] == ends[0]);
    CHECK(ends[2] == ends[0]);
    // the samples the first two runs share (every second of the first) see the same state; the
    // third run relabels, which changes the order of the sums and so their last bits
    REQUIRE(temperature[0].size() == 61);
    REQUIRE(temperature[1].size() == 31);
    for (std::size_t row = 0; row < temperature[1].size(); ++row) CHECK(temperature[1][row] == temperature[0][2 * row]);
  }
  fs::remove_all(dir);
}
