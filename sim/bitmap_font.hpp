// A 5x7 dot font for the labels, axes and legends of the simulator's pictures, so they need
// no font library. Lower-case letters are drawn as capitals.
#pragma once

#include <array>
#include <cstdint>

namespace arplan::sim {

constexpr int kGlyphWidth = 5, kGlyphHeight = 7, kGlyphAdvance = 6;

// Rows top to bottom; bit 4 is the leftmost dot. Unknown characters draw as a box.
const std::array<uint8_t, kGlyphHeight>& glyph(char c);

}  // namespace arplan::sim
