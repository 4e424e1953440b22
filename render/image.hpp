#pragma once
// An RGBA8 image, row 0 at the top, and its PNG file form (libpng).
#include <cstdint>
#include <filesystem>
#include <vector>

namespace testbed::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, rows top to bottom

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}
  const std::uint8_t* pixel(int x, int y) const {
    return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
  }
};

// PNG bytes of the image, encoded for speed: frames are intermediate files, and PNG
// encoding costs about ten times the drawing (specs/platform.md section 4).
std::vector<std::uint8_t> encode_png(const Image& image);
// Written to a temporary name and renamed; throws FileError naming the path.
void write_png(const std::filesystem::path& path, const Image& image);
// Throws FileError naming the path when it is missing or not an 8-bit RGB(A) PNG.
Image read_png(const std::filesystem::path& path);

}  // namespace testbed::render
