// A tiny built-in 5×7 bitmap font for the overlay: upper-case letters, digits and
// " .,-+=:/()<>_%?". Lower case is drawn as upper case; any other character as '?'.
#pragma once

#include <array>
#include <cstdint>

namespace dyadsim::render::font {

inline constexpr int kColumns = 5;   // font pixels per glyph, wide
inline constexpr int kRows = 7;      // font pixels per glyph, high
inline constexpr int kAdvance = 6;   // font pixels from one glyph to the next

// Rows top to bottom; in each row bit 4 is the leftmost pixel, bit 0 the rightmost.
using Glyph = std::array<std::uint8_t, kRows>;
const Glyph& glyph(char c);

}  // namespace dyadsim::render::font
