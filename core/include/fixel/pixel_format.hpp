// Pixel formats of the renderer's output lines, and packing of 8-bit RGB into them.
// Owns: the PixelFormat list, its sizes and names, quantisation (rounding and optional
// 4x4 ordered dithering) and the byte layout of every format.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "fixel/config.hpp"

namespace fixel {

// One pixel as the shader produces it: 8 bits per channel, 0..255.
struct PixelRgb8 {
  uint8_t r;
  uint8_t g;
  uint8_t b;
};

// Byte layouts (x = pixel index in the line, bytes in memory order):
enum class PixelFormat : uint8_t {
  rgb565_be,  // 2 B: RRRRRGGG GGGBBBBB, high byte first (MIPI DCS panels over SPI)
  rgb565_le,  // 2 B: same 16-bit value, low byte first (PL110, little-endian fbdev, GUD)
  bgr565_be,  // 2 B: BBBBBGGG GGGRRRRR, high byte first (panels wired BGR)
  bgr565_le,  // 2 B: same value, low byte first
  rgb666,     // 3 B: R, G, B, each colour in bits 7..2, bits 1..0 zero (DCS COLMOD 0x66)
  rgb888,     // 3 B: R, G, B
  xrgb8888,   // 4 B: the 32-bit value 0x00RRGGBB little-endian, i.e. B, G, R, 0 (DRM XRGB8888)
  grey4,      // 4 bits per pixel, two pixels per byte, even x in the high nibble (SSD0323)
  mono1,      // 1 bit per pixel, 8 pixels per byte, x = 0 in bit 7; 1 = lit (luma >= 128)
};
constexpr int kPixelFormatCount = 9;

// Bits per pixel of a format.
constexpr uint32_t bits_per_pixel(PixelFormat f) noexcept {
  switch (f) {
    case PixelFormat::rgb565_be:
    case PixelFormat::rgb565_le:
    case PixelFormat::bgr565_be:
    case PixelFormat::bgr565_le: return 16;
    case PixelFormat::rgb666:
    case PixelFormat::rgb888: return 24;
    case PixelFormat::xrgb8888: return 32;
    case PixelFormat::grey4: return 4;
    case PixelFormat::mono1: return 1;
  }
  return 0;
}

// Is the format compiled into this build (fixel/config.hpp)?
constexpr bool pixel_format_compiled_in(PixelFormat f) noexcept {
  switch (f) {
    case PixelFormat::rgb565_be:
    case PixelFormat::rgb565_le: return config::kFormatRgb565;
    case PixelFormat::bgr565_be:
    case PixelFormat::bgr565_le: return config::kFormatBgr565;
    case PixelFormat::rgb666: return config::kFormatRgb666;
    case PixelFormat::rgb888: return config::kFormatRgb888;
    case PixelFormat::xrgb8888: return config::kFormatXrgb8888;
    case PixelFormat::grey4: return config::kFormatGrey4;
    case PixelFormat::mono1: return config::kFormatMono1;
  }
  return false;
}

// Bytes of one line of `width` pixels (sub-byte formats round up; a line always starts
// on a byte boundary).
constexpr size_t line_bytes(PixelFormat f, uint32_t width) noexcept {
  return (static_cast<size_t>(width) * bits_per_pixel(f) + 7u) / 8u;
}

// Stable lower-case names ("rgb565_be", ...); "?" for an invalid value.
const char* pixel_format_name(PixelFormat f) noexcept;
// Parses a name as printed by pixel_format_name; also accepts "rgb565" (= rgb565_be) and
// "bgr565" (= bgr565_be). Returns false (and leaves `out` alone) for an unknown name.
bool parse_pixel_format(const char* name, PixelFormat& out) noexcept;
// True for the formats of 16 bits or fewer, where ordered dithering is offered.
constexpr bool pixel_format_ditherable(PixelFormat f) noexcept { return bits_per_pixel(f) <= 16; }

// ---- quantisation ----------------------------------------------------------------------
// x / 255 for 0 <= x <= 65534, exact, without a divide (M0 has none).
constexpr uint32_t div255(uint32_t x) noexcept { return (x + 1u + (x >> 8)) >> 8; }

// Quantises an 8-bit value v to `levels_minus_1` + 1 levels: q = floor((v*m + t) / 255).
// t = 127 is round-to-nearest (ties cannot occur: 255 is odd). Dithering replaces t by a
// threshold in 7..247 whose mean over a 4x4 tile is 127 (see dither_threshold).
constexpr uint32_t quantize8(uint32_t v, uint32_t levels_minus_1, uint32_t t) noexcept {
  return div255(v * levels_minus_1 + t);
}
constexpr uint32_t kRoundThreshold = 127;

// 4x4 Bayer ordered-dither threshold for pixel (x, y): (2*B[y&3][x&3] + 1) * 255 / 32,
// rounded down, with B the classic 0..15 Bayer matrix. Deterministic in (x, y).
uint32_t dither_threshold(uint32_t x, uint32_t y) noexcept;

// Luma for grey formats: (77 R + 150 G + 29 B + 128) >> 8 (BT.601 weights in 1/256).
constexpr uint32_t luma8(PixelRgb8 c) noexcept {
  return (77u * c.r + 150u * c.g + 29u * c.b + 128u) >> 8;
}

// Packs one pixel at index x into `line` (which holds line_bytes(f, width) bytes). Sub-byte
// formats update only their own bits. `t` is the quantisation threshold (kRoundThreshold or
// dither_threshold(x, y)); it is ignored by the 24- and 32-bit formats.
void pack_pixel(PixelFormat f, uint8_t* line, uint32_t x, PixelRgb8 c, uint32_t t) noexcept;

// Packs n pixels into `line` starting at pixel index x0, for line y (y only selects the
// dither row). With dither == false every pixel uses kRoundThreshold.
void pack_span(PixelFormat f, const PixelRgb8* src, uint32_t n, uint8_t* line, uint32_t x0,
               uint32_t y, bool dither) noexcept;

// Fills pixels [x0, x0 + n) of a line with one colour (background), dithered or not.
void fill_span(PixelFormat f, PixelRgb8 c, uint32_t n, uint8_t* line, uint32_t x0, uint32_t y,
               bool dither) noexcept;

// Reads back pixel x of a packed line as 8-bit RGB, expanding each channel by bit
// replication (5 -> 8 bits: (v << 3) | (v >> 2), grey g -> g * 17, mono 0/255). For tests,
// viewers and display simulators.
PixelRgb8 unpack_pixel(PixelFormat f, const uint8_t* line, uint32_t x) noexcept;

}  // namespace fixel
