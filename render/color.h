#pragma once
// 8-bit RGB colours: VTK's chart pens and brushes take 0–255 integers (floats in [0, 1] are
// silently treated as almost-black), so the whole render API uses this one type.
namespace grainflow::render {

struct Color {
  unsigned char r = 0;
  unsigned char g = 0;
  unsigned char b = 0;
};

inline bool operator==(Color a, Color b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

/// A colour-blind-safe categorical palette (Okabe–Ito order), used for series and clusters.
inline constexpr Color palette[] = {{0, 114, 178},  {213, 94, 0},   {0, 158, 115}, {204, 121, 167},
                                    {230, 159, 0},  {86, 180, 233}, {240, 228, 66}, {0, 0, 0}};
inline constexpr int palette_size = sizeof(palette) / sizeof(palette[0]);

}  // namespace grainflow::render
