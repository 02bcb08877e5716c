#include "render/colormap.h"

#include <algorithm>
#include <cmath>

namespace grainflow::render {

Color viridis(double t) {
  // Samples of matplotlib's viridis at t = 0, 1/8, ..., 1.
  static constexpr unsigned char table[9][3] = {{68, 1, 84},    {71, 44, 122},  {59, 81, 139},
                                                {44, 113, 142}, {33, 144, 141}, {39, 173, 129},
                                                {92, 200, 99},  {170, 220, 50}, {253, 231, 37}};
  const double s = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 8.0;
  const int i = std::min(7, static_cast<int>(s));
  const double f = s - i;
  const auto mix = [&](int c) {
    return static_cast<unsigned char>(std::lround((1.0 - f) * table[i][c] + f * table[i + 1][c]));
  };
  return {mix(0), mix(1), mix(2)};
}

Color map_color(double value, ColorMap map, double min, double max) {
  if (map == ColorMap::categorical) {
    if (!std::isfinite(value)) return unclustered_grey;
    const long id = std::lround(value);
    if (id < 0) return unclustered_grey;
    return palette[id % palette_size];
  }
  return viridis(max > min ? (value - min) / (max - min) : 0.5);
}

std::vector<unsigned char> map_colors(const std::vector<double>& values, ColorMap map, double min, double max) {
  std::vector<unsigned char> rgb;
  rgb.reserve(3 * values.size());
  for (double v : values) {
    const Color c = map_color(v, map, min, max);
    rgb.insert(rgb.end(), {c.r, c.g, c.b});
  }
  return rgb;
}

}  // namespace grainflow::render
