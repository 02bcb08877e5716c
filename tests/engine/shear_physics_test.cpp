// Validation case 4 of physics.md §4.5 and issue 4: simple shear flow with Lees–Edwards boundaries.
#include <catch2/catch.hpp>

#include "analysis/kinetic_theory.h"
#include "engine/boundary_lees_edwards.h"
#include "engine/observe_stress.h"
#include "engine/observe_thermo.h"
#include "engine/simulation.h"
#include "tests/engine/system_fixture.h"

using namespace grainflow;
using grainflow::testing::cubic_box;
using grainflow::testing::prepared_periodic;
using grainflow::testing::run_collisions;

namespace {

template <int D>
struct ShearSystem {
  Vec<D> box;
  Kinematics<D> kin;
  Simulation<D, LeesEdwardsBoundary<D>> sim;
  PressureTensorObserver<D> stress;

  ShearSystem(std::size_t n, double phi, double e, std::uint64_t seed, double shear_rate = 1.0)
      : box(cubic_box<D>(n, phi)), kin(make_kinematics(box, shear_rate)),
        sim(LeesEdwardsBoundary<D>(box, shear_rate), sheared(prepared_periodic<D>(n, phi, seed), kin),
            settings(e)),
        stress(kin) {
    sim.add_observer(stress);
  }

  static Kinematics<D> make_kinematics(const Vec<D>& box, double rate) {
    Kinematics<D> k;
    k.shear_rate = rate;
    k.shear_centre = 0.5 * box[1];
    return k;
  }
  static ParticleStore<D> sheared(ParticleStore<D> p, const Kinematics<D>& kin) {
    for (std::size_t i = 0; i < p.size(); ++i) p.velocity(i) += kin.streaming_velocity(p.position(i));
    return p;
  }
  static SimulationSettings<D> settings(double e) {
    SimulationSettings<D> s;
    s.rule.restitution = e;
    s.check_event_order = true;
    return s;
  }
  double kinetic_energy() {
    sim.synchronize();
    return measure_thermo<D>(sim.view(), kin).kinetic_energy;
  }
  typename PressureTensorObserver<D>::Interval close() {
    sim.synchronize();
    return stress.close_interval(sim.view(), box.prod());
  }
};

}  // namespace

// The peculiar kinetic energy changes only by shear work and collisional loss:
// ΔK = (−P_xy γ̇ − Γ) V Δt, exactly, over any interval — with the kinetic stress integrated along
// every flight and collisions across the sheared boundary included. Tolerance 1e-8: round-off.
TEST_CASE("shear work minus dissipation equals the change of peculiar kinetic energy", "[physics][shear]") {
  for (double e : {0.85, 1.0}) {
    ShearSystem<3> s(500, 0.3, e, 3);
    run_collisions(s.sim, 20000);
    s.close();
    const double k0 = s.kinetic_energy();
    run_collisions(s.sim, 50000);
    const auto interval = s.close();
    const double k1 = s.kinetic_energy();
    const double volume = s.box.prod();
    const double predicted = (-interval.pressure(0, 1) * 1.0 - interval.dissipation_rate) * volume * interval.duration;
    INFO("e = " << e << ": dK = " << k1 - k0 << ", (-Pxy gamma - Gamma) V dt = " << predicted);
    CHECK(k1 - k0 == Approx(predicted).epsilon(1e-8).margin(1e-8 * k0));
    if (e == 1.0) CHECK(k1 > k0);  // viscous heating without dissipation
  }
  ShearSystem<2> s2(400, 0.4, 0.9, 3);
  run_collisions(s2.sim, 20000);
  s2.close();
  const double k0 = s2.kinetic_energy();
  run_collisions(s2.sim, 50000);
  const auto interval = s2.close();
  const double predicted = (-interval.pressure(0, 1) - interval.dissipation_rate) * s2.box.prod() * interval.duration;
  CHECK(s2.kinetic_energy() - k0 == Approx(predicted).epsilon(1e-8).margin(1e-8 * k0));
}

// 3D, φ = 0.3, e = 0.85, N = 1372, γ̇ = 1 (issue 4): an established EDMD code (DynamO, kinetic
// stress corrected) gives S* = 0.284 and T* = 0.718 (±0.5%); match within 3%. Steady energy
// balance −P_xy γ̇ = Γ within 1% over the averaging window (≥ 1000 collisions per particle after
// discarding 500, physics.md case 4). Kinetic theory at Navier–Stokes order (GD99, Lun) is 4–15%
// high here, and the test records that sign.
TEST_CASE("steady simple shear matches the reference MD stress and temperature", "[physics][shear]") {
  constexpr std::size_t n = 1372;
  ShearSystem<3> s(n, 0.3, 0.85, 5);
  run_collisions(s.sim, 500 * n / 2);
  s.close();
  run_collisions(s.sim, 1000 * n / 2);
  const auto interval = s.close();
  const double temperature = s.kinetic_energy() * 2.0 / (3.0 * n);  // final T, for information
  const double rho_p = material_density<3>(1.0, 1.0);
  const double s_star = -interval.pressure(0, 1) / rho_p;
  const double t_star = interval.kinetic.trace() / 3.0 / (static_cast<double>(n) / s.box.prod());  // time-averaged T
  const double balance = -interval.pressure(0, 1) / interval.dissipation_rate;
  const auto gd = analysis::steady_shear_gd99(0.3, 0.85);
  const auto lun = analysis::steady_shear_lun(0.3, 0.85);
  INFO("S* = " << s_star << ", T* = " << t_star << " (final " << temperature << "), balance = " << balance
               << ", GD99 S* = " << gd.shear_stress << ", Lun S* = " << lun.shear_stress);
  CHECK(s_star == Approx(0.284).epsilon(0.03));
  CHECK(t_star == Approx(0.718).epsilon(0.03));
  CHECK(balance == Approx(1.0).epsilon(0.01));
  CHECK(gd.shear_stress > s_star);
  CHECK(lun.shear_stress > s_star);
}

// DynamO's Lees–Edwards regression anchor (physics.md §4.5): N = 1372, nσ³ = 0.5, e = 0.9, γ̇ = 1
// gives a steady mean free time of 0.113196/γ̇, to 1%.
TEST_CASE("Lees-Edwards mean free time matches DynamO's shear regression test", "[physics][shear]") {
  constexpr std::size_t n = 1372;
  ShearSystem<3> s(n, 0.5 * pi / 6.0, 0.9, 7);
  run_collisions(s.sim, 500 * n / 2);
  const double t0 = s.sim.time();
  const auto c0 = s.sim.collisions();
  run_collisions(s.sim, 1000 * n / 2);
  const double mean_free_time = (s.sim.time() - t0) / (2.0 * static_cast<double>(s.sim.collisions() - c0) / n);
  CHECK(mean_free_time == Approx(0.113196).epsilon(0.01));
}

// A small sheared box stays homogeneous and its mean velocity profile is the imposed linear one:
// the fitted slope of ⟨v_x⟩(y) over 8 strips equals γ̇ within 3% (strip means are averaged over
// 40 snapshots; their noise, √(T/(N_strip·snapshots)) ≈ 0.01, is 2% of γ̇ L_y/8).
TEST_CASE("homogeneous shear has the imposed linear velocity profile", "[physics][shear]") {
  constexpr std::size_t n = 500;
  ShearSystem<3> s(n, 0.3, 0.9, 9);
  run_collisions(s.sim, 200 * n / 2);
  constexpr int strips = 8;
  std::vector<double> sum(strips, 0.0), count(strips, 0.0);
  for (int k = 0; k < 40; ++k) {
    run_collisions(s.sim, 5 * n / 2);
    s.sim.synchronize();
    for (std::size_t i = 0; i < n; ++i) {
      const int b = std::min(strips - 1, static_cast<int>(s.sim.particles().position(i)[1] / s.box[1] * strips));
      sum[b] += s.sim.particles().velocity(i)[0];
      count[b] += 1.0;
    }
  }
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int b = 0; b < strips; ++b) {
    const double y = (b + 0.5) * s.box[1] / strips, v = sum[b] / count[b];
    sx += y;
    sy += v;
    sxx += y * y;
    sxy += y * v;
  }
  const double slope = (strips * sxy - sx * sy) / (strips * sxx - sx * sx);
  CHECK(slope == Approx(1.0).epsilon(0.03));
}
