#pragma once
// Shared by figures 5–7: the conduction runs of physics.md validation case 5 (3D, L_x = 40σ,
// L_y = L_z = 20σ, φ = 0.1, N = 3056, e = 0.9, T_c = 1, T_h = 4) and their analysed profiles.
#include "analysis/conduction_profiles.h"
#include "render/chart_spec.h"
#include "reproduce/recipe.h"

namespace grainflow::reproduce {

inline constexpr int conduction_particles = 3056;
inline constexpr double conduction_phi = 0.1, conduction_restitution = 0.9;
/// The external-force case (Fig. 6): F = −0.015 T_c/σ per particle, from the hot wall to the cold.
/// (physics.md proposes −0.05; with it the cooled gas collapses against the cold wall — n ≈ 0.8,
/// nothing beyond x ≈ 14σ, the hot wall untouched — while −0.015 separates ∇T = 0 from ∇n = 0 by
/// ~1.5σ and keeps gas across the whole box; measured.)
inline constexpr double conduction_force = -0.015;

RunSpec conduction_spec(const std::string& figure, double force, Quality q);
analysis::ConductionProfiles conduction_profiles(const FigureContext& ctx, const RunSpec& run);

/// Grey bands over the Knudsen layers (2.5 local mean free paths from each wall).
std::vector<render::XBand> knudsen_bands(const analysis::ConductionProfiles& p);

/// One profile panel: MD points with error bars over x, the Knudsen layers shaded, no legend.
render::Panel profile_panel(const std::string& title, const std::string& ylabel, const analysis::Profile& profile,
                            const analysis::ConductionProfiles& all, render::Color colour);

/// Writes the profile table (x, n, T, q, q_NS, P_xx at centres, λ, bulk flag) as CSV.
void write_profile_csv(const analysis::ConductionProfiles& p, const std::string& path);

}  // namespace grainflow::reproduce
