#pragma once
// Per-particle colours from a scalar: a perceptually uniform sequential map (viridis) for
// densities, speeds and energies, and a categorical palette for cluster ids.
#include <vector>

#include "render/color.h"

namespace grainflow::render {

enum class ColorMap {
  sequential,   ///< viridis from min (dark blue) to max (yellow); values outside are clamped
  categorical,  ///< integer ids: palette[id mod palette_size]; negative ids (unclustered) grey
};

/// Colour of unclustered particles (id −1) in the categorical map.
inline constexpr Color unclustered_grey{170, 170, 170};

/// Viridis at t ∈ [0, 1] (clamped), interpolated between 9 samples of the matplotlib table.
Color viridis(double t);

/// Colour of one value: sequential maps value over [min, max] (max ≤ min paints everything at
/// t = 0.5); categorical rounds value to the nearest integer id.
Color map_color(double value, ColorMap map, double min, double max);

/// Interleaved RGB bytes (3 per value) for every value.
std::vector<unsigned char> map_colors(const std::vector<double>& values, ColorMap map, double min, double max);

}  // namespace grainflow::render
