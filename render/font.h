#pragma once
// Text in every figure uses a TrueType file loaded with SetFontFile, because VTK's built-in fonts
// cover Latin-1 only and labels need σ, ζ, µ, τ, φ.
#include <string>

#include "render/color.h"

class vtkTextProperty;

namespace grainflow::render {

/// DejaVu Sans from fonts-dejavu-core; throws std::runtime_error if it is not installed.
std::string default_font_file();

/// font_file if non-empty (must exist), otherwise default_font_file().
std::string resolve_font_file(const std::string& font_file);

/// Sets a text property to the font file at size_points (scaled by the window DPI / 72 when drawn).
void apply_font(vtkTextProperty* text, const std::string& font_file, int size_points, Color color = {});

}  // namespace grainflow::render
