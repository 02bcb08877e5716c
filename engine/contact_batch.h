#pragma once
// The 3D pair test on four neighbours at once (AVX2 + FMA): the earliest contact of particle i
// with any of four neighbour records, under a constant contact distance, with the same formulas
// as the scalar test in Simulation::scan_cell_ballistic.
//
// Why: the scalar pair loop was 45% of an elastic run's instructions (bench/RESULTS.md), about 45
// instructions per rejected pair, and its b ≥ 0 branch goes either way at random. Here each lane's
// record is read as two 4-double rows (position + clock, velocity + counter bits), extrapolated and
// differenced in that row form, and only r and v are transposed for the three dot products.
//
// Every sum and product is evaluated in the order in which GCC contracts the scalar test
// (-ffp-contract=fast, FMA): a dot product as fma(z, z', fma(x, x', y·y')), the discriminant as
// fma(b, b, −round(v²·c)). The trajectories of the two are then bit-identical, which
// tests/engine/simulation_equivalence_test.cpp checks in eight systems; a compiler that contracts
// differently fails that test, not the physics.
//
// Lanes that cannot collide are masked, never branched on, so the arithmetic of the masked lanes
// (NaN square roots, divisions by zero) is computed and discarded; no floating-point trap is ever
// enabled in grainflow.
#include <cstdint>

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#define GRAINFLOW_CONTACT_BATCH 1
#else
#define GRAINFLOW_CONTACT_BATCH 0
#endif

namespace grainflow {

/// i's state as the particles of one neighbour cell see it: its position less the cell's image
/// shift and its velocity less the image's velocity shift, as rows (x, y, z, 0) — the fourth
/// element is zero so that the unused fourth element of r and v stays a finite number.
struct alignas(32) ImageState {
  double position[4];
  double velocity[4];
};

/// The earliest contact found in a batch: the lane and the absolute time, or lane −1.
struct BatchContact {
  int lane = -1;
  double time = 0.0;
};

#if GRAINFLOW_CONTACT_BATCH

namespace contact_batch_detail {

/// The first three rows of the transpose of the 4×4 matrix whose rows are a, b, c, d.
inline void transpose_xyz(__m256d a, __m256d b, __m256d c, __m256d d, __m256d& x, __m256d& y, __m256d& z) {
  const __m256d ab_lo = _mm256_unpacklo_pd(a, b);  // a0 b0 a2 b2
  const __m256d ab_hi = _mm256_unpackhi_pd(a, b);  // a1 b1 a3 b3
  const __m256d cd_lo = _mm256_unpacklo_pd(c, d);
  const __m256d cd_hi = _mm256_unpackhi_pd(c, d);
  x = _mm256_permute2f128_pd(ab_lo, cd_lo, 0x20);  // a0 b0 c0 d0
  y = _mm256_permute2f128_pd(ab_hi, cd_hi, 0x20);  // a1 b1 c1 d1
  z = _mm256_permute2f128_pd(ab_lo, cd_lo, 0x31);  // a2 b2 c2 d2
}

/// One lane in row form: r = x_i' − x_j(now), v = v_i' − v_j(now).
template <bool Force>
[[gnu::always_inline]] inline void lane_rows(const double* record, const ImageState& image, __m256d now,
                                             __m256d half, __m256d g, __m256d& r, __m256d& v) {
  const __m256d position = _mm256_load_pd(record);  // x y z t
  // the fourth double of the velocity row holds the counter and cell bits (a denormal): zero it
  const __m256d velocity = _mm256_blend_pd(_mm256_load_pd(record + 4), _mm256_setzero_pd(), 0b1000);
  const __m256d dt = _mm256_sub_pd(now, _mm256_permute4x64_pd(position, 0xFF));
  __m256d at_now = _mm256_fmadd_pd(velocity, dt, position);  // the clock lane is not used
  __m256d velocity_now = velocity;
  if constexpr (Force) {
    at_now = _mm256_fmadd_pd(_mm256_mul_pd(_mm256_mul_pd(half, dt), dt), g, at_now);  // + (½ dt · dt) g
    velocity_now = _mm256_fmadd_pd(g, dt, velocity);
  }
  r = _mm256_sub_pd(_mm256_load_pd(image.position), at_now);
  v = _mm256_sub_pd(_mm256_load_pd(image.velocity), velocity_now);
}

}  // namespace contact_batch_detail

/// The earliest contact earlier than best_time among lanes [0, lanes) (at most 4; unused lanes must
/// still point at a valid record and image). records[l] points at a 64-byte-aligned
/// ParticleRecord<3> (position, clock, velocity, counter, cell); images[l] at i's image state for
/// that record's cell; g is the acceleration (x, y, z, 0), read only when Force.
/// Pairs that cannot beat best_time are masked before the square root by the bound
/// s ≥ c/(−2b), with the scalar test's margin. Ties go to the lowest lane, as in a sequential loop.
template <bool Force>
inline BatchContact earliest_contact_batch(const double* const records[4], const ImageState* const images[4],
                                           int lanes, double now, double best_time, double sigma2, const double* g) {
  using namespace contact_batch_detail;
  const __m256d now4 = _mm256_set1_pd(now);
  const __m256d g4 = Force ? _mm256_load_pd(g) : _mm256_setzero_pd();
  const __m256d half = _mm256_set1_pd(0.5);
  __m256d r0, r1, r2, r3, v0, v1, v2, v3;
  lane_rows<Force>(records[0], *images[0], now4, half, g4, r0, v0);
  lane_rows<Force>(records[1], *images[1], now4, half, g4, r1, v1);
  lane_rows<Force>(records[2], *images[2], now4, half, g4, r2, v2);
  lane_rows<Force>(records[3], *images[3], now4, half, g4, r3, v3);
  __m256d rx, ry, rz, vx, vy, vz;
  transpose_xyz(r0, r1, r2, r3, rx, ry, rz);
  transpose_xyz(v0, v1, v2, v3, vx, vy, vz);

  const __m256d b = _mm256_fmadd_pd(rz, vz, _mm256_fmadd_pd(rx, vx, _mm256_mul_pd(ry, vy)));
  const __m256d r2sum = _mm256_fmadd_pd(rz, rz, _mm256_fmadd_pd(rx, rx, _mm256_mul_pd(ry, ry)));
  const __m256d gap = _mm256_sub_pd(r2sum, _mm256_set1_pd(sigma2));
  const __m256d zero = _mm256_setzero_pd();
  const __m256d lane_index = _mm256_set_pd(3.0, 2.0, 1.0, 0.0);
  __m256d live = _mm256_and_pd(_mm256_cmp_pd(b, zero, _CMP_LT_OQ),
                               _mm256_cmp_pd(lane_index, _mm256_set1_pd(static_cast<double>(lanes)), _CMP_LT_OQ));
  // the scalar test's filter: gap > −2b (best − now)(1 + 1e-9) cannot win (best = ∞ rejects nothing)
  const __m256d minus_2b = _mm256_mul_pd(_mm256_set1_pd(-2.0), b);
  const __m256d reach =
      _mm256_mul_pd(_mm256_mul_pd(minus_2b, _mm256_set1_pd(best_time - now)), _mm256_set1_pd(1.0 + 1e-9));
  live = _mm256_and_pd(live, _mm256_cmp_pd(gap, reach, _CMP_LE_OQ));
  if (_mm256_movemask_pd(live) == 0) return {};
  const __m256d v2sum = _mm256_fmadd_pd(vz, vz, _mm256_fmadd_pd(vx, vx, _mm256_mul_pd(vy, vy)));
  const __m256d disc = _mm256_fmsub_pd(b, b, _mm256_mul_pd(v2sum, gap));
  const __m256d touching = _mm256_cmp_pd(gap, zero, _CMP_LE_OQ);  // touching and approaching: now
  live = _mm256_and_pd(live, _mm256_or_pd(touching, _mm256_cmp_pd(disc, zero, _CMP_GT_OQ)));
  if (_mm256_movemask_pd(live) == 0) return {};
  const __m256d s = _mm256_div_pd(gap, _mm256_sub_pd(_mm256_sqrt_pd(disc), b));
  const __m256d time = _mm256_blendv_pd(_mm256_set1_pd(__builtin_inf()),
                                        _mm256_add_pd(now4, _mm256_blendv_pd(s, zero, touching)), live);
  // the lane of the smallest time; ties to the lowest lane
  __m256d least = _mm256_min_pd(time, _mm256_permute_pd(time, 0b0101));
  least = _mm256_min_pd(least, _mm256_permute2f128_pd(least, least, 0x01));
  const double t = _mm256_cvtsd_f64(least);
  if (!(t < best_time)) return {};
  const int at = __builtin_ctz(static_cast<unsigned>(_mm256_movemask_pd(_mm256_cmp_pd(time, least, _CMP_EQ_OQ))));
  return {at, t};
}

#endif  // GRAINFLOW_CONTACT_BATCH

}  // namespace grainflow
