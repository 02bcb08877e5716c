#pragma once
// Fourier-mode diagnostics of one Frame at the smallest wavevectors of the box: the static structure
// factor S(k) (clustering) and the transverse velocity modes u⊥(k) (vortices), plus the fraction of
// kinetic energy carried by the coarse-grained flow field. physics.md §3.3.
#include <array>
#include <vector>

#include "analysis/density_field.h"
#include "engine/frame.h"

namespace grainflow::analysis {

/// The smallest nonzero wavevector along each axis a: k_a = 2π/L_a ê_a. For lees_edwards the x
/// wavevector is the sheared reciprocal vector (2π/L_x, −2πδx/(L_x L_y), 0), the only choice
/// compatible with the sliding-brick periodicity at the frame's instant; y and z are unchanged.
/// Returns `dimension` vectors (unused components 0).
std::vector<std::array<double, 3>> smallest_wavevectors(const Frame& frame);

/// S(k) = |Σ_j exp(ik·r_j)|²/N at the smallest wavevectors.
/// Homogeneous reference: S(k) → S(0) (kinetic_theory.h) for kL ≪ 1 in a hard-sphere fluid;
/// exactly 1 on average for uncorrelated (ideal-gas) positions, where |ρ_k|²/N is exponentially
/// distributed with unit mean for N ≫ 1.
struct StructureFactor {
  std::vector<double> per_axis;  ///< S(k_a), a = x, y(, z)
  double mean = 0.0;             ///< average over the axes
};
StructureFactor structure_factor(const Frame& frame);

/// Transverse velocity modes at the smallest wavevectors.
///
/// u⊥(k) = (1/N) Σ_j c_j⊥ exp(ik·r_j), c_j⊥ = c_j − (c_j·k̂)k̂, with c_j the peculiar velocity
/// (Lees–Edwards streaming removed) minus the mean velocity of all particles, and
/// T = (m/(dN)) Σ_j |c_j|².
/// Homogeneous expectation (velocities independent of positions, Maxwellian with variance T/m per
/// component): E|u⊥|² = (d − 1)(T/m)/N up to O(1/N²) from the mean subtraction, so
/// E[relative_energy] = 1 where relative_energy = N m|u⊥|²/((d − 1)T). A growing vortex mode makes
/// relative_energy ≫ 1. Example: v_x = A sin(2πy/L_y) on uniformly spread particles gives
/// u⊥(k_y) = (iA/2) x̂, |u⊥|² = A²/4.
struct TransverseModes {
  std::vector<double> squared_amplitude;  ///< |u⊥(k_a)|² per axis, units of velocity²
  std::vector<double> relative_energy;    ///< N m|u⊥(k_a)|²/((d − 1)T) per axis (1 = noise level)
  double mean_relative_energy = 0.0;      ///< average over the axes
  double temperature = 0.0;               ///< T used for the normalisation
};
TransverseModes transverse_modes(const Frame& frame, double mass = 1.0);

/// Fraction of the kinetic energy in the coarse-grained flow:
/// f = Σ_cells N_c |u_c|² / Σ_j |c_j|² with c_j the peculiar velocity minus the global mean and u_c
/// the cell mean of c (from density_field with the given options). Homogeneous noise floor: each
/// occupied cell's mean carries d T/m × 1 of variance, so E f ≈ M_occupied/N (number of occupied
/// cells over N); vortex flow raises f toward 1.
double flow_energy_fraction(const Frame& frame, const DensityFieldOptions& options = {});

}  // namespace grainflow::analysis
