// fixel/color.hpp: quantisation of shaded channels to the panel's bit depth.
//
// Owns: quantize (round half up) and quantize_dither (ordered dithering), from UQ1.15
// channels (0..32768 = [0, 1], as shade() returns them) to an integer level 0..2^bits - 1,
// for bits in 1..8 (8: RGB888, 6: RGB666 / the green of RGB565, 5: RGB565 red/blue, 4: grey4,
// 1: mono), and the BT.601 luma used for grey and mono panels.
// Rounding: level = floor(c * (2^bits - 1) + t) with t = 1/2 (quantize) or the Bayer
// threshold (quantize_dither, dither.hpp); c > 1 is clamped to 1. Exact integer arithmetic
// (c * max fits 32 bits), so host and MCU agree.
#pragma once

#include "fixel/dither.hpp"
#include "fixel/lighting.hpp"

namespace fixel {

constexpr uint32_t quantize_dither(uint32_t c_q15, int bits, uint32_t threshold_q15) noexcept {
  if (c_q15 > 32768u) c_q15 = 32768u;
  const uint32_t maxv = (1u << bits) - 1u;
  const uint32_t level = (c_q15 * maxv + threshold_q15) >> 15;
  return level > maxv ? maxv : level;
}

constexpr uint32_t quantize(uint32_t c_q15, int bits) noexcept {
  return quantize_dither(c_q15, bits, 16384u);
}

// Luma Y = 0.299 R + 0.587 G + 0.114 B on UQ1.15 channels (weights in Q16 summing to 65536).
constexpr uint32_t luma_q15(Rgb15 c) noexcept {
  return (19595u * c.r + 38470u * c.g + 7471u * c.b + 32768u) >> 16;
}

struct Rgb8 {
  uint8_t r, g, b;
};

// 8 bits per channel, optionally dithered at pixel (x, y).
constexpr Rgb8 to_rgb8(Rgb15 c, Dither d = Dither::none, uint32_t x = 0, uint32_t y = 0) noexcept {
  const uint32_t t = dither_threshold_q15(d, x, y);
  return {static_cast<uint8_t>(quantize_dither(c.r, 8, t)),
          static_cast<uint8_t>(quantize_dither(c.g, 8, t)),
          static_cast<uint8_t>(quantize_dither(c.b, 8, t))};
}

}  // namespace fixel
