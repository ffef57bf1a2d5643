#include "render/image.h"

#include <png.h>

#include <stdexcept>
#include <string>

#include "common/atomic_file.h"

namespace testbed::render {
namespace {

void Append(png_structp png, png_bytep data, png_size_t size) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), size);
}

void NoFlush(png_structp) {}

// libpng reports errors by longjmp back here; nothing is read after the jump but the result.
bool Encode(png_structp png, png_infop info, std::string* out, const Image& image) {
  if (setjmp(png_jmpbuf(png)) != 0) return false;
  png_set_write_fn(png, out, Append, NoFlush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) png_write_row(png, const_cast<png_bytep>(image.Pixel(0, y)));
  png_write_end(png, nullptr);
  return true;
}

}  // namespace

void WritePng(const Image& image, const std::filesystem::path& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3) {
    throw std::invalid_argument("WritePng: inconsistent image " + std::to_string(image.width) +
                                "x" + std::to_string(image.height));
  }
  std::string bytes;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  const bool ok = png && info && Encode(png, info, &bytes, image);
  png_destroy_write_struct(png ? &png : nullptr, info ? &info : nullptr);
  if (!ok) throw std::runtime_error("cannot encode PNG '" + path.string() + "'");
  common::WriteFileAtomically(path, bytes);  // NAME.partial, then rename
}

}  // namespace testbed::render
