// The performance paths of the event loop against their definitions: after a cell crossing only
// the newly entered layer of cells is scanned (every boundary must name exactly the cells that
// became neighbours), and relabelling a state along a space-filling curve changes no collision.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "engine/boundary_lees_edwards.h"
#include "engine/boundary_periodic.h"
#include "engine/boundary_thermal_walls.h"
#include "engine/simulation.h"
#include "tests/engine/collision_sequences.h"
#include "tests/engine/system_fixture.h"

using namespace grainflow;

namespace {

/// The image a walk gives each cell: its particles appear next to the scanning cell at x + shift
/// and move with v + shift_vx ê_x.
template <int D>
struct Image {
  Vec<D> shift;
  double shift_vx;
};

template <int D, class Boundary>
std::map<std::int32_t, Image<D>> neighbours(const Boundary& b, const CellGrid<D>& grid,
                                            const typename CellGrid<D>::Coords& c) {
  std::map<std::int32_t, Image<D>> out;
  b.for_each_neighbour_cell(grid, c, 0.3, [&](std::int32_t cell, const Vec<D>& shift, double shift_vx) {
    CHECK(out.count(cell) == 0);  // every cell once
    out[cell] = {shift, shift_vx};
  });
  return out;
}

/// Each visited cell's image lies next to c: along every axis its centre, shifted, is at most
/// `reach` cell widths from c's centre (1 for a plain 3^D neighbourhood; the sliding rows of
/// Lees–Edwards span 5 cells along x: up to 3 widths).
template <int D>
void check_images_adjacent(const CellGrid<D>& grid, const typename CellGrid<D>::Coords& c,
                           const std::map<std::int32_t, Image<D>>& images, double reach_x) {
  for (const auto& [cell, image] : images) {
    const auto n = grid.coords(cell);
    for (int k = 0; k < D; ++k) {
      const double distance = std::abs((n[k] - c[k]) * grid.width(k) + image.shift[k]) / grid.width(k);
      CHECK(distance <= (k == 0 ? reach_x : 1.0) + 1e-9);
    }
  }
}

/// For every cell and every face: entered ∪ old neighbourhood ⊇ new neighbourhood, entered ⊆ new,
/// and the entered cells carry the images the full walk of the new cell gives them.
template <int D, class Boundary>
void check_layers(const Boundary& b, const CellGrid<D>& grid, bool walls_along_x, double reach_x = 1.0) {
  using Coords = typename CellGrid<D>::Coords;
  int partial = 0;
  for (std::int32_t index = 0; index < static_cast<std::int32_t>(grid.size()); ++index) {
    const Coords old_cell = grid.coords(index);
    check_images_adjacent<D>(grid, old_cell, neighbours<D>(b, grid, old_cell), reach_x);
    for (int axis = 0; axis < D; ++axis)
      for (int direction : {-1, +1}) {
        Coords c = old_cell;
        c[axis] += direction;
        if (walls_along_x && axis == 0 && (c[0] < 0 || c[0] >= grid.count(0))) continue;
        c[axis] = wrap_cell(c[axis], grid.count(axis));
        std::map<std::int32_t, Image<D>> entered;
        if (!b.for_each_entered_cell(grid, c, axis, direction, 0.3,
                                     [&](std::int32_t cell, const Vec<D>& shift, double shift_vx) {
                                       entered[cell] = {shift, shift_vx};
                                     }))
          continue;  // the boundary asks for a full scan here
        ++partial;
        const auto before = neighbours<D>(b, grid, old_cell), after = neighbours<D>(b, grid, c);
        for (const auto& [cell, image] : entered) {
          REQUIRE(after.count(cell) == 1);
          CHECK(image.shift == after.at(cell).shift);
          CHECK(image.shift_vx == after.at(cell).shift_vx);
        }
        for (const auto& kv : after) CHECK((before.count(kv.first) == 1 || entered.count(kv.first) == 1));
      }
  }
  CHECK(partial > 0);
}

template <int D>
std::vector<std::tuple<std::uint32_t, std::uint32_t, double>> collisions_of(ParticleStore<D> p, const Vec<D>& box,
                                                                            const std::vector<std::uint32_t>& label) {
  struct Log : Observer<D> {
    const std::vector<std::uint32_t>* label;
    std::vector<std::tuple<std::uint32_t, std::uint32_t, double>> events;
    bool wants_collisions() const override { return true; }
    void on_collision(const CollisionRecord<D>& c) override {
      const std::uint32_t a = (*label)[c.i], b = (*label)[c.j];
      events.emplace_back(std::min(a, b), std::max(a, b), c.time);
    }
  } log;
  log.label = &label;
  SimulationSettings<D> settings;
  settings.rule.restitution = 0.9;
  Simulation<D, PeriodicBoundary<D>> sim(PeriodicBoundary<D>(box), std::move(p), settings);
  sim.add_observer(log);
  grainflow::testing::run_collisions(sim, 600);
  return log.events;
}

}  // namespace

TEST_CASE("after a cell crossing the entered layer completes the neighbourhood", "[unit][cells]") {
  const CellGrid<3> g3(Vec<3>(7.0, 6.0, 5.0), 1.0, 0);
  check_layers<3>(PeriodicBoundary<3>(Vec<3>(7.0, 6.0, 5.0)), g3, false);
  check_layers<3>(ThermalWallBoundary<3>(Vec<3>(7.0, 6.0, 5.0), 1.0, 1.0, 2.0, 1.0, Rng(1)), g3, true);
  // Lees–Edwards cells are sheared: the lab-frame adjacency of check_images_adjacent does not apply
  // to its image rows (the completeness test below checks its geometry pair by pair)
  LeesEdwardsBoundary<3> shear(Vec<3>(7.0, 6.0, 5.0), 0.5);
  const CellGrid<3> sheared(Vec<3>(7.0, 6.0, 5.0), shear.cell_sides(1.0), 0);
  shear.attach_grid(sheared, 1.0);
  shear.start_epoch(0.3);
  check_layers<3>(shear, sheared, false, 1e9);
  const CellGrid<2> g2(Vec<2>(6.0, 5.0), 1.0, 0);
  check_layers<2>(PeriodicBoundary<2>(Vec<2>(6.0, 5.0)), g2, false);
  check_layers<2>(ThermalWallBoundary<2>(Vec<2>(6.0, 5.0), 1.0, 1.0, 2.0, 1.0, Rng(1)), g2, true);
}

TEST_CASE("relabelling along a space-filling curve changes no collision", "[unit][cells]") {
  const std::size_t n = 400;
  const Vec<3> box = grainflow::testing::cubic_box<3>(n, 0.3);
  const ParticleStore<3> p = grainflow::testing::prepared_periodic<3>(n, 0.3, 5);
  const std::vector<std::uint32_t> order = spatial_order<3>(p.positions(), box, 1.0);
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < n; ++k) REQUIRE(sorted[k] == k);  // a permutation
  ParticleStore<3> relabelled = p;
  relabelled.permute(order);
  std::vector<std::uint32_t> identity(n);
  for (std::size_t k = 0; k < n; ++k) identity[k] = static_cast<std::uint32_t>(k);
  const auto a = collisions_of<3>(p, box, identity);
  const auto b = collisions_of<3>(relabelled, box, order);  // reported under the original labels
  grainflow::testing::require_same_collisions(a, b);
}

namespace {

/// Sheared Lees–Edwards cells, pair by pair: at times spread over several epochs (tilts from −s_e/2
/// to s_e/2, both ends included), every pair closer than the contact distance (the Lees–Edwards
/// minimum image of `pair`) is visited by the walk of the first particle's cell, at an image that
/// reproduces that separation. This is the geometric claim the sheared cells rest on:
/// w_x ≥ σ √(1 + (s_e/2)²) and the 4-cell image rows.
template <int D>
void check_sheared_cells_complete(const Vec<D>& box, double shear_rate) {
  LeesEdwardsBoundary<D> b(box, shear_rate);  // the random times below cover every offset δ(t)
  const CellGrid<D> grid(box, b.cell_sides(1.0), 0);
  b.attach_grid(grid, 1.0);
  REQUIRE(b.epoch_strain() >= LeesEdwardsBoundary<D>::minimum_epoch_strain);
  Rng rng(11);
  const double epoch = b.epoch_strain() / std::abs(shear_rate);
  std::size_t close_pairs = 0, image_row_pairs = 0;
  for (int sample = 0; sample < 60; ++sample) {
    // the epochs' ends (largest tilt) and random times in between
    double t = sample % 3 == 0 ? (sample / 3 + 0.5) * epoch * (1.0 - 1e-12) : 9.0 * epoch * rng.uniform();
    b.start_epoch(t);
    CHECK(std::abs(b.tilt(t)) <= 0.5 * b.epoch_strain() * (1.0 + 1e-9));
    std::vector<Vec<D>> x(300);
    std::vector<std::int32_t> cell(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      for (int k = 0; k < D; ++k) x[i][k] = box[k] * rng.uniform();
      cell[i] = grid.linear(b.place(grid, x[i], t));
    }
    for (std::size_t i = 0; i < x.size(); ++i) {
      std::map<std::int32_t, std::vector<Vec<D>>> images;  // cell → shifts visited
      b.for_each_neighbour_cell(grid, grid.coords(cell[i]), t,
                                [&](std::int32_t c, const Vec<D>& shift, double) { images[c].push_back(shift); });
      for (std::size_t j = 0; j < x.size(); ++j) {
        if (j == i) continue;
        Vec<D> r, v;
        b.pair(x[i], Vec<D>::Zero(), x[j], Vec<D>::Zero(), t, r, v);
        if (r.norm() >= 1.0) continue;
        ++close_pairs;
        if (std::abs(x[i][1] - x[j][1]) > 0.5 * box[1]) ++image_row_pairs;
        bool found = false;
        for (const Vec<D>& shift : images[cell[j]]) found = found || ((x[i] - x[j] - shift) - r).norm() < 1e-9;
        CHECK(found);
      }
    }
  }
  CHECK(close_pairs > 1000);
  CHECK(image_row_pairs > 50);  // pairs across the sliding faces were tested
}

/// A sheared system, synchronised every 0.1 collisions per particle: no two particles overlap.
/// (Six epochs: each ends with every particle placed in the reset cells.)
/// A collision the sheared cells missed lets the pair pass through each other, overlapping for
/// about one free flight (≈ 10 samples here), so a systematic miss cannot hide between samples.
template <int D>
void check_no_overlap_under_shear(double shear_rate, double restitution) {
  const std::size_t n = 250;
  const Vec<D> box = grainflow::testing::cubic_box<D>(n, 0.3);
  ParticleStore<D> p = grainflow::testing::prepared_periodic<D>(n, 0.3, 17);
  for (std::size_t i = 0; i < n; ++i) p.velocity(i)[0] += shear_rate * (p.position(i)[1] - 0.5 * box[1]);
  SimulationSettings<D> settings;
  settings.rule.restitution = restitution;
  settings.check_event_order = true;
  Simulation<D, LeesEdwardsBoundary<D>> sim(LeesEdwardsBoundary<D>(box, shear_rate), std::move(p), settings);
  const double epoch = sim.boundary().epoch_strain() / shear_rate;
  double worst = 1.0;
  int samples = 0;
  sim.set_collision_trigger(sim.collisions() + n / 20);
  sim.run([&](auto& s) {
    const auto q = s.view();  // every particle at the current time
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        Vec<D> r, v;
        s.boundary().pair(q.position(i), q.velocity(i), q.position(j), q.velocity(j), s.time(), r, v);
        worst = std::min(worst, r.squaredNorm());
      }
    s.set_collision_trigger(s.collisions() + n / 20);
    return ++samples < 20000 && s.time() < 6.5 * epoch;
  });
  INFO("epochs passed: " << sim.time() / epoch << " in " << samples << " samples, closest approach "
                         << std::sqrt(worst));
  CHECK(sim.time() > 6.0 * epoch);
  CHECK(std::sqrt(worst) > 1.0 - 1e-9);
}

}  // namespace

TEST_CASE("sheared Lees–Edwards cells visit every pair in contact range", "[unit][cells]") {
  check_sheared_cells_complete<3>(Vec<3>(7.3, 6.1, 5.2), 0.5);
  check_sheared_cells_complete<3>(Vec<3>(5.1, 14.3, 5.0), -0.7);  // tall: images far outside [0, L_x)
  check_sheared_cells_complete<3>(Vec<3>(12.04, 12.04, 12.04), 1.0);
  check_sheared_cells_complete<2>(Vec<2>(6.2, 9.1), 0.8);
}

TEST_CASE("no overlap arises in sheared systems across many cell epochs", "[unit][cells]") {
  check_no_overlap_under_shear<3>(2.0, 0.85);
  check_no_overlap_under_shear<3>(0.5, 0.95);
  check_no_overlap_under_shear<2>(1.5, 0.9);
}

// Simulation::schedule passes the collision candidate's delay as a horizon, and the Lees–Edwards
// boundary then skips the quadratic exit through its moving x faces when the flight cannot reach
// them in time. At random states, tilts and horizons the skipped exit must be one that the full
// computation puts after the horizon, and every other answer must be the full one, bit for bit.
TEST_CASE("Lees–Edwards exits skipped before the horizon are later than it", "[unit][cells]") {
  const Vec<3> box(12.04, 12.04, 12.04);
  LeesEdwardsBoundary<3> b(box, 1.0);
  const CellGrid<3> grid(box, b.cell_sides(1.0), 0);
  b.attach_grid(grid, 1.0);
  Rng rng(12);
  std::size_t skipped = 0, kept = 0;
  for (int sample = 0; sample < 100000; ++sample) {
    const double t = 7.0 * b.epoch_strain() * rng.uniform();
    b.start_epoch(t);
    Vec<3> x, v;
    for (int k = 0; k < 3; ++k) {
      x[k] = box[k] * rng.uniform();
      v[k] = rng.normal();
    }
    v[0] += b.streaming_velocity(x)[0];  // lab-frame velocities, as in a sheared run
    const auto c = b.place(grid, x, t);
    const ExitPrediction full = b.cell_exit(grid, c, 0, x, v, Vec<3>::Zero(), false, t, never);
    const double horizon = 0.6 * std::pow(10.0, -3.0 + 4.0 * rng.uniform());  // around the mean free time, ~0.1–0.3
    const ExitPrediction e = b.cell_exit(grid, c, 0, x, v, Vec<3>::Zero(), false, t, horizon);
    if (e.delay == never && full.delay != never) {
      ++skipped;
      REQUIRE(full.delay > horizon);
    } else {
      ++kept;
      REQUIRE(e.delay == full.delay);
      REQUIRE(e.direction == full.direction);
    }
  }
  CHECK(skipped > 20000);
  CHECK(kept > 20000);
}
