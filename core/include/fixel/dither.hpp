// fixel/dither.hpp: ordered (Bayer) dithering thresholds, deterministic by pixel (x, y).
//
// Owns: Dither (none, bayer4, bayer8), the Bayer index matrices (built by the recursive
// construction M2n = [[4M, 4M+2], [4M+3, 4M+1]]) and dither_threshold_q15. The threshold is
// the fraction added before truncating to the target level (color.hpp, quantize_dither):
// (index + 1/2) / N^2 for an N x N matrix, or exactly 1/2 for `none` (plain rounding).
#pragma once

#include <stdint.h>

namespace fixel {

enum class Dither : uint8_t { none, bayer4, bayer8 };

namespace detail {
struct Bayer8 {
  uint8_t m[8][8];
};
constexpr Bayer8 make_bayer8() noexcept {
  Bayer8 b{};
  b.m[0][0] = 0;
  for (int size = 1; size < 8; size *= 2) {
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const int v = 4 * b.m[y][x];
        b.m[y][x] = static_cast<uint8_t>(v);
        b.m[y][x + size] = static_cast<uint8_t>(v + 2);
        b.m[y + size][x] = static_cast<uint8_t>(v + 3);
        b.m[y + size][x + size] = static_cast<uint8_t>(v + 1);
      }
  }
  return b;
}
inline constexpr Bayer8 kBayer8 = make_bayer8();
}  // namespace detail

// Bayer index at (x, y): 0..15 for bayer4 (the construction makes the top-left 4x4 of the 8x8
// matrix 4 times the 4x4 one), 0..63 for bayer8.
constexpr uint32_t bayer_index(Dither d, uint32_t x, uint32_t y) noexcept {
  if (d == Dither::bayer8) return detail::kBayer8.m[y & 7u][x & 7u];
  if (d == Dither::bayer4) return detail::kBayer8.m[y & 3u][x & 3u] / 4u;
  return 0;
}

// Threshold in UQ0.15 (32768 = 1): (index + 1/2) / N^2, or 1/2 without dithering.
constexpr uint32_t dither_threshold_q15(Dither d, uint32_t x, uint32_t y) noexcept {
  switch (d) {
    case Dither::bayer4: return (2u * bayer_index(d, x, y) + 1u) * 1024u;  // /32 * 32768
    case Dither::bayer8: return (2u * bayer_index(d, x, y) + 1u) * 256u;   // /128 * 32768
    case Dither::none: break;
  }
  return 16384u;
}

}  // namespace fixel
