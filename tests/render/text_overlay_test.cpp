// The text overlay: it writes light glyphs on a dark band where asked, nothing elsewhere,
// the same bytes every time, and a missing font is an error naming the file.
#include "render/text_overlay.h"

#include <gtest/gtest.h>

namespace testbed::render {
namespace {

Image Grey(int w, int h) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgb.assign(static_cast<size_t>(w) * h * 3, 200);
  return img;
}

TEST(TextOverlay, DrawsGlyphsOnABandAndNothingElsewhere) {
  const TextOverlay overlay;
  Image img = Grey(320, 120);
  overlay.Draw(&img, 10, 10, "t 1.00 s");
  int bright = 0, dark = 0;
  for (int y = 6; y < 37; ++y) {
    for (int x = 4; x < 100; ++x) {
      const int v = img.Pixel(x, y)[0];
      bright += v > 200;
      dark += v < 100;
    }
  }
  EXPECT_GT(bright, 30);   // glyph pixels, whiter than the grey
  EXPECT_GT(dark, 300);    // the band
  EXPECT_EQ(img.Pixel(300, 100)[0], 200);  // far from the text: untouched
  Image again = Grey(320, 120);
  overlay.Draw(&again, 10, 10, "t 1.00 s");
  EXPECT_TRUE(img.rgb == again.rgb);
  Image clipped = Grey(40, 20);
  overlay.Draw(&clipped, 30, 15, "clipped at the edge");  // must not write out of bounds
  EXPECT_EQ(clipped.rgb.size(), 40u * 20u * 3u);
}

TEST(TextOverlay, MissingFontNamesTheFile) {
  try {
    TextOverlay overlay("/nonexistent/font.ttf");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/font.ttf"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace testbed::render
