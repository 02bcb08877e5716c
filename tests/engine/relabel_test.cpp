// Mid-run relabelling (Simulation::relabel_spatially): reordering the slots along a Morton curve
// changes no state and no collision (up to round-off), and the run file keeps every particle in its
// row, so trajectories stay continuous across the relabel points of `grainflow run`.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <tuple>

#include "engine/run_driver.h"
#include "engine/run_file_reader.h"
#include "engine/simulation.h"
#include "tests/engine/collision_sequences.h"
#include "tests/engine/reliability_support.h"
#include "tests/engine/system_fixture.h"

using namespace grainflow;
namespace fs = std::filesystem;

namespace {

using Event = grainflow::testing::CollisionEvent;

/// Collisions after the first `before` ones, as (smaller label, larger label, time), with either a
/// plain rebuild() or a relabel_spatially() in between.
std::vector<Event> collisions_after(std::uint64_t before, bool relabel, std::vector<std::uint32_t>* labels_after) {
  const std::size_t n = 2000;
  const Vec<3> box = grainflow::testing::cubic_box<3>(n, 0.3);
  SimulationSettings<3> settings;
  settings.rule.restitution = 0.9;
  Simulation<3, PeriodicBoundary<3>> sim(PeriodicBoundary<3>(box), grainflow::testing::prepared_periodic<3>(n, 0.3, 8),
                                         settings);
  grainflow::testing::run_collisions(sim, before);
  if (relabel) {
    sim.synchronize();
    const ParticleStore<3> old = sim.particles();
    sim.relabel_spatially();
    const auto& labels = sim.labels();
    for (std::size_t k = 0; k < n; ++k) {  // the same particle, bit for bit, in its new slot
      REQUIRE(sim.particles().position(k) == old.position(labels[k]));
      REQUIRE(sim.particles().velocity(k) == old.velocity(labels[k]));
      REQUIRE(sim.particles().counter(k) == old.counter(labels[k]));
    }
  } else {
    sim.rebuild();
  }
  if (labels_after) *labels_after = sim.labels();
  struct Log : Observer<3> {
    const std::vector<std::uint32_t>* labels;
    std::vector<Event> events;
    bool wants_collisions() const override { return true; }
    void on_collision(const CollisionRecord<3>& c) override {
      const std::uint32_t a = (*labels)[c.i], b = (*labels)[c.j];
      events.emplace_back(std::min(a, b), std::max(a, b), c.time);
    }
  } log;
  log.labels = &sim.labels();
  sim.add_observer(log);
  grainflow::testing::run_collisions(sim, 3000);
  return log.events;
}

}  // namespace

TEST_CASE("relabelling the slots mid-run changes no collision", "[unit][cells]") {
  std::vector<std::uint32_t> labels;
  const auto a = collisions_after(20000, false, nullptr);
  const auto b = collisions_after(20000, true, &labels);
  std::vector<std::uint32_t> sorted = labels;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) REQUIRE(sorted[k] == k);  // a permutation
  std::size_t moved = 0;
  for (std::size_t k = 0; k < labels.size(); ++k) moved += labels[k] != k;
  CHECK(moved > labels.size() / 2);  // 20 collisions per particle scramble the order of t = 0
  // the two runs differ only by round-off (pair roots computed from the other partner's side)
  grainflow::testing::require_same_collisions(a, b);
}

// `grainflow run` with run.relabel_interval = 20. Frames are written by label: from one
// snapshot to the next (Δτ = 1, about 0.2 time units) a particle moves ~0.3σ; a row that changed
// particle at a relabel point would jump by ~L/4 = 4σ on average.
TEST_CASE("run files keep each particle in its row across relabel points", "[unit][cells]") {
  const fs::path dir = grainflow::reliability::scratch("relabel");
  RunOptions opt;
  opt.progress = false;
  opt.output = (dir / "run.h5").string();
  execute_run(parse_config_text("", {"system.particles=3000", "system.restitution=1", "run.collisions_per_particle=45",
                                     "output.snapshot_interval=1", "run.relabel_interval=20"}),
              opt);
  RunFileReader reader(opt.output);
  REQUIRE(reader.frame_count() == 46);
  double worst_mean = 0.0;
  for (std::size_t f = 1; f < reader.frame_count(); ++f) {
    const Frame a = reader.frame(f - 1), b = reader.frame(f);
    double sum = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      double d2 = 0.0;
      for (std::size_t k = 0; k < 3; ++k) {
        double d = b.positions[3 * i + k] - a.positions[3 * i + k];
        d -= a.box[k] * std::round(d / a.box[k]);
        d2 += d * d;
      }
      sum += std::sqrt(d2);
    }
    worst_mean = std::max(worst_mean, sum / static_cast<double>(a.size()));
  }
  INFO("largest mean displacement between frames " << worst_mean << " σ");
  CHECK(worst_mean < 0.6);
  fs::remove_all(dir);
}
