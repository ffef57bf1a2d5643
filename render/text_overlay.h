// Text drawn onto a rendered image (the time, v, a, ω overlay), rasterised by FreeType
// from a TrueType font (Debian's fonts-dejavu-core unless $TESTBED_FONT names another).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "render/image.h"

namespace testbed::render {

// $TESTBED_FONT when set and not empty, else Debian's DejaVu Sans Mono at its system path.
std::filesystem::path DefaultOverlayFont();

class TextOverlay {
 public:
  // Throws std::runtime_error naming the font file when it cannot be loaded.
  explicit TextOverlay(const std::filesystem::path& font = DefaultOverlayFont(),
                       int pixel_size = 18);
  ~TextOverlay();
  TextOverlay(const TextOverlay&) = delete;
  TextOverlay& operator=(const TextOverlay&) = delete;

  // Draws one line of ASCII text with its top-left corner at (x, y) (pixels) on a
  // translucent dark band, in white, clipped to the image.
  void Draw(Image* image, int x, int y, const std::string& text) const;

  // The advance width of `text` (pixels) and the height of one line with its band.
  int TextWidth(const std::string& text) const;
  int LineHeight() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace testbed::render
