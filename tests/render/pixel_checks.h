#pragma once
// Pixel helpers shared by the render tests: images are checked by colour, not just by existence.
#include <cstdlib>
#include <string>

#include "render/color.h"
#include "render/offscreen_window.h"

namespace grainflow::render::test {

inline bool close_to(std::array<unsigned char, 3> p, Color c, int tolerance) {
  return std::abs(p[0] - c.r) <= tolerance && std::abs(p[1] - c.g) <= tolerance && std::abs(p[2] - c.b) <= tolerance;
}

/// Pixels differing from white by more than a few levels.
inline long count_non_white(const RgbImage& image) {
  long n = 0;
  for (std::size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
    if (image.rgb[i] < 250 || image.rgb[i + 1] < 250 || image.rgb[i + 2] < 250) ++n;
  }
  return n;
}

/// True when some pixel within radius of (x, y) has colour c (within tolerance per channel).
inline bool colour_near(const RgbImage& image, double x, double y, Color c, int radius, int tolerance) {
  const int cx = static_cast<int>(x + 0.5);
  const int cy = static_cast<int>(y + 0.5);
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const int px = cx + dx;
      const int py = cy + dy;
      if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
      if (close_to(image.at(px, py), c, tolerance)) return true;
    }
  }
  return false;
}

inline std::string read_text(const std::string& path) {
  std::string text;
  if (FILE* f = std::fopen(path.c_str(), "rb")) {
    char buffer[4096];
    std::size_t got = 0;
    while ((got = std::fread(buffer, 1, sizeof buffer, f)) > 0) text.append(buffer, got);
    std::fclose(f);
  }
  return text;
}

}  // namespace grainflow::render::test
