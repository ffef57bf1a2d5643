#include "render/text_overlay.h"

#include <cstdlib>

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <stdexcept>
#include <string>

namespace testbed::render {

struct TextOverlay::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  int size = 18;
};

std::filesystem::path DefaultOverlayFont() {
  if (const char* env = std::getenv("TESTBED_FONT"); env != nullptr && *env != '\0') return env;
  return "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf";
}

TextOverlay::TextOverlay(const std::filesystem::path& font, int pixel_size)
    : impl_(std::make_unique<Impl>()) {
  if (pixel_size < 4 || pixel_size > 512) {
    throw std::invalid_argument("TextOverlay: pixel size must be 4..512, got " + std::to_string(pixel_size));
  }
  impl_->size = pixel_size;
  if (FT_Init_FreeType(&impl_->library) != 0) throw std::runtime_error("FreeType: cannot initialise");
  if (FT_New_Face(impl_->library, font.c_str(), 0, &impl_->face) != 0) {
    FT_Done_FreeType(impl_->library);
    throw std::runtime_error("overlay font '" + font.string() +
                             "' cannot be loaded (Debian: apt-get install fonts-dejavu-core)");
  }
  if (FT_Set_Pixel_Sizes(impl_->face, 0, static_cast<FT_UInt>(pixel_size)) != 0) {
    FT_Done_Face(impl_->face);
    FT_Done_FreeType(impl_->library);
    throw std::runtime_error("overlay font '" + font.string() + "' has no size " + std::to_string(pixel_size));
  }
}

TextOverlay::~TextOverlay() {
  FT_Done_Face(impl_->face);
  FT_Done_FreeType(impl_->library);
}

int TextOverlay::TextWidth(const std::string& text) const {
  int width = 0;
  for (char c : text) {
    if (FT_Load_Char(impl_->face, static_cast<unsigned char>(c), FT_LOAD_DEFAULT) == 0) {
      width += static_cast<int>(impl_->face->glyph->advance.x >> 6);
    }
  }
  return width;
}

int TextOverlay::LineHeight() const { return impl_->size + impl_->size / 2; }

void TextOverlay::Draw(Image* image, int x, int y, const std::string& text) const {
  FT_Face face = impl_->face;
  const int line = LineHeight();
  // The band: darken the background so white text reads on any scene.
  const int width = TextWidth(text);
  const int x0 = std::max(0, x - 6), x1 = std::min(image->width, x + width + 6);
  const int y0 = std::max(0, y - 4), y1 = std::min(image->height, y + line);
  for (int py = y0; py < y1; ++py) {
    for (int px = x0; px < x1; ++px) {
      std::uint8_t* p = &image->rgb[3 * (static_cast<size_t>(py) * image->width + px)];
      for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>(p[k] * 2 / 5);
    }
  }
  int pen = x;
  const int baseline = y + impl_->size;
  for (char c : text) {
    if (FT_Load_Char(face, static_cast<unsigned char>(c), FT_LOAD_RENDER | FT_LOAD_NO_BITMAP) != 0) continue;
    const FT_GlyphSlot g = face->glyph;
    if (g->bitmap.pixel_mode != FT_PIXEL_MODE_GRAY || g->bitmap.pitch < 0) {
      pen += static_cast<int>(g->advance.x >> 6);
      continue;
    }
    for (unsigned row = 0; row < g->bitmap.rows; ++row) {
      for (unsigned col = 0; col < g->bitmap.width; ++col) {
        const int px = pen + g->bitmap_left + static_cast<int>(col);
        const int py = baseline - g->bitmap_top + static_cast<int>(row);
        if (px < 0 || py < 0 || px >= image->width || py >= image->height) continue;
        const int alpha = g->bitmap.buffer[row * static_cast<unsigned>(g->bitmap.pitch) + col];
        std::uint8_t* p = &image->rgb[3 * (static_cast<size_t>(py) * image->width + px)];
        for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>((p[k] * (255 - alpha) + 255 * alpha) / 255);
      }
    }
    pen += static_cast<int>(g->advance.x >> 6);
  }
}

}  // namespace testbed::render
