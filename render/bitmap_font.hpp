#pragma once
// The renderer's own 5x7 bitmap font (assets/fonts/testbed-5x7.txt, compiled in), so text
// needs no system font. Printable ASCII; anything else draws as '?'.
#include <array>
#include <cstdint>
#include <string_view>

namespace testbed::render {

inline constexpr int kGlyphWidth = 5, kGlyphHeight = 7;
inline constexpr int kCellWidth = 6, kCellHeight = 9;  // glyph plus spacing

using Glyph = std::array<std::uint8_t, kGlyphHeight>;  // rows top to bottom, bit 4 = left

// The glyph of `c`. The table is parsed once, on first use; a malformed font asset is a
// build defect and throws std::logic_error naming the line.
const Glyph& glyph(char c);

// Width in pixels of `text` at `scale` pixels per font pixel.
inline int text_width(std::string_view text, int scale) {
  return static_cast<int>(text.size()) * kCellWidth * scale;
}

}  // namespace testbed::render
