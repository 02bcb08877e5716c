// Determinism: the same configuration and seed give byte-identical datasets (every geometry), and
// the event-order assertion mode (run.check_event_order) checks without changing the trajectory.
#include <catch2/catch.hpp>

#include <filesystem>

#include "engine/run_driver.h"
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

