// An 8-bit RGB image, rows top to bottom, and its PNG file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace testbed::render {

struct Image {
  int width = 0;   // pixels
  int height = 0;  // pixels
  std::vector<std::uint8_t> rgb;  // width·height·3 bytes, row-major from the top
  const std::uint8_t* Pixel(int x, int y) const { return &rgb[3 * (static_cast<size_t>(y) * width + x)]; }
};

// Writes the image as PNG (libpng) whole or not at all (NAME.partial, then rename).
// Throws std::runtime_error naming the path.
void WritePng(const Image& image, const std::filesystem::path& path);

}  // namespace testbed::render
