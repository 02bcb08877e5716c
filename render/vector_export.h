#pragma once
// Vector output of whatever a render window shows: SVG through GL2PS (vtkGL2PSExporter; VTK 9.1's
// vtkSVGExporter and vtkPDFExporter are broken) and PDF by converting that SVG with rsvg-convert.
#include <string>

class vtkRenderWindow;

namespace grainflow::render {

/// Writes the window's scene as SVG with real vector paths (text as paths, so Greek glyphs
/// survive without fonts). path must end in ".svg". Throws std::runtime_error on failure.
void write_svg(vtkRenderWindow* window, const std::string& path);

/// Runs `rsvg-convert -f pdf` (package librsvg2-bin) on an SVG file; throws std::runtime_error
/// when the tool is missing or fails.
void svg_to_pdf(const std::string& svg_path, const std::string& pdf_path);

}  // namespace grainflow::render
