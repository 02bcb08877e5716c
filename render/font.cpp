#include "render/font.h"

#include <fstream>
#include <stdexcept>

#include <vtkTextProperty.h>

namespace grainflow::render {

std::string default_font_file() {
  static const char* const candidates[] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                                           "/usr/share/fonts/TTF/DejaVuSans.ttf",
                                           "/usr/share/fonts/dejavu/DejaVuSans.ttf"};
  for (const char* path : candidates) {
    if (std::ifstream(path).good()) return path;
  }
  throw std::runtime_error("DejaVuSans.ttf not found (install fonts-dejavu-core); it is needed for Greek labels");
}

std::string resolve_font_file(const std::string& font_file) {
  if (font_file.empty()) return default_font_file();
  if (!std::ifstream(font_file).good()) throw std::runtime_error("font file '" + font_file + "' cannot be read");
  return font_file;
}

void apply_font(vtkTextProperty* text, const std::string& font_file, int size_points, Color color) {
  text->SetFontFamily(VTK_FONT_FILE);
  text->SetFontFile(font_file.c_str());
  text->SetFontSize(size_points);
  text->SetColor(color.r / 255.0, color.g / 255.0, color.b / 255.0);
  text->SetBold(false);
  text->SetItalic(false);
  text->SetShadow(false);
}

}  // namespace grainflow::render
