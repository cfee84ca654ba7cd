// Test patterns that prove each display path pixel-exact before any rendering
// is involved. Shared, header-only and freestanding: the firmware draws them,
// the host tests (tests/qemu/) compute the expected image from the same
// functions. Each pattern changes between horizontally adjacent pixels and is
// asymmetric in x and y, so a nibble swap, a transposition, a mirrored axis,
// a red/blue swap or an off-by-one line shows up as a mismatch.
#pragma once
#include <stdint.h>

namespace fw::pattern {

// 4-bit grey level at (x, y), for the 128x64 SSD0323.
constexpr uint8_t grey4(int x, int y) {
  return static_cast<uint8_t>((x * 3 + y * 5 + (x >> 4)) & 15);
}

// RGB565 at (x, y) for a w x h panel: red ramps with x, green with y, blue
// is a checker of 8x8 cells whose level depends on the cell.
constexpr uint16_t rgb565(int x, int y, int w, int h) {
  const int r = (x * 31) / (w - 1);
  const int g = (y * 63) / (h - 1);
  const int b = (((x >> 3) ^ (y >> 3)) & 1) ? ((x + 2 * y) & 31) : 0;
  return static_cast<uint16_t>((r << 11) | (g << 5) | b);
}

}  // namespace fw::pattern
