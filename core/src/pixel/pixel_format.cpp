// Pixel packing for every PixelFormat (see pixel_format.hpp for the layouts).
#include "fixel/pixel_format.hpp"

namespace fixel {
namespace {

// Classic 4x4 Bayer matrix, values 0..15.
constexpr uint8_t kBayer4[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};

bool same(const char* a, const char* b) noexcept {
  while (*a != '\0' && *a == *b) {
    ++a;
    ++b;
  }
  return *a == *b;
}

inline uint8_t u8(uint32_t v) noexcept { return static_cast<uint8_t>(v & 0xFFu); }

inline uint32_t q5(uint32_t v, uint32_t t) noexcept { return quantize8(v, 31, t); }
inline uint32_t q6(uint32_t v, uint32_t t) noexcept { return quantize8(v, 63, t); }

inline void put16(uint8_t* p, uint32_t v, bool big_endian) noexcept {
  if (big_endian) {
    p[0] = u8(v >> 8);
    p[1] = u8(v);
  } else {
    p[0] = u8(v);
    p[1] = u8(v >> 8);
  }
}

}  // namespace

const char* pixel_format_name(PixelFormat f) noexcept {
  switch (f) {
    case PixelFormat::rgb565_be: return "rgb565_be";
    case PixelFormat::rgb565_le: return "rgb565_le";
    case PixelFormat::bgr565_be: return "bgr565_be";
    case PixelFormat::bgr565_le: return "bgr565_le";
    case PixelFormat::rgb666: return "rgb666";
    case PixelFormat::rgb888: return "rgb888";
    case PixelFormat::xrgb8888: return "xrgb8888";
    case PixelFormat::grey4: return "grey4";
    case PixelFormat::mono1: return "mono1";
  }
  return "?";
}

bool parse_pixel_format(const char* name, PixelFormat& out) noexcept {
  if (name == nullptr) return false;
  if (same(name, "rgb565")) {
    out = PixelFormat::rgb565_be;
    return true;
  }
  if (same(name, "bgr565")) {
    out = PixelFormat::bgr565_be;
    return true;
  }
  for (int i = 0; i < kPixelFormatCount; ++i) {
    const auto f = static_cast<PixelFormat>(i);
    if (same(name, pixel_format_name(f))) {
      out = f;
      return true;
    }
  }
  return false;
}

uint32_t dither_threshold(uint32_t x, uint32_t y) noexcept {
  return ((2u * kBayer4[y & 3u][x & 3u] + 1u) * 255u) / 32u;
}

void pack_pixel(PixelFormat f, uint8_t* line, uint32_t x, PixelRgb8 c, uint32_t t) noexcept {
  switch (f) {
    case PixelFormat::rgb565_be:
    case PixelFormat::rgb565_le: {
      if constexpr (!config::kFormatRgb565) return;  // compiled out: the renderer refuses it
      const uint32_t v = (q5(c.r, t) << 11) | (q6(c.g, t) << 5) | q5(c.b, t);
      put16(line + 2u * x, v, f == PixelFormat::rgb565_be);
      return;
    }
    case PixelFormat::bgr565_be:
    case PixelFormat::bgr565_le: {
      if constexpr (!config::kFormatBgr565) return;  // compiled out: the renderer refuses it
      const uint32_t v = (q5(c.b, t) << 11) | (q6(c.g, t) << 5) | q5(c.r, t);
      put16(line + 2u * x, v, f == PixelFormat::bgr565_be);
      return;
    }
    case PixelFormat::rgb666: {
      if constexpr (!config::kFormatRgb666) return;  // compiled out: the renderer refuses it
      // Rounded to 6 bits; 24-bit format, so never dithered.
      uint8_t* p = line + 3u * x;
      p[0] = u8(q6(c.r, kRoundThreshold) << 2);
      p[1] = u8(q6(c.g, kRoundThreshold) << 2);
      p[2] = u8(q6(c.b, kRoundThreshold) << 2);
      return;
    }
    case PixelFormat::rgb888: {
      if constexpr (!config::kFormatRgb888) return;  // compiled out: the renderer refuses it
      uint8_t* p = line + 3u * x;
      p[0] = c.r;
      p[1] = c.g;
      p[2] = c.b;
      return;
    }
    case PixelFormat::xrgb8888: {
      if constexpr (!config::kFormatXrgb8888) return;  // compiled out: the renderer refuses it
      uint8_t* p = line + 4u * x;
      p[0] = c.b;
      p[1] = c.g;
      p[2] = c.r;
      p[3] = 0;
      return;
    }
    case PixelFormat::grey4: {
      if constexpr (!config::kFormatGrey4) return;  // compiled out: the renderer refuses it
      const uint32_t g = quantize8(luma8(c), 15, t);
      uint8_t& b = line[x >> 1];
      if ((x & 1u) == 0u) {
        b = u8((b & 0x0Fu) | (g << 4));
      } else {
        b = u8((b & 0xF0u) | g);
      }
      return;
    }
    case PixelFormat::mono1: {
      if constexpr (!config::kFormatMono1) return;  // compiled out: the renderer refuses it
      // 1 level step: lit when luma*1 + t >= 255, i.e. luma >= 128 undithered.
      const uint32_t on = quantize8(luma8(c), 1, t);
      const uint32_t bit = 0x80u >> (x & 7u);
      uint8_t& b = line[x >> 3];
      b = u8(on != 0u ? (b | bit) : (b & ~bit));
      return;
    }
  }
}

void pack_span(PixelFormat f, const PixelRgb8* src, uint32_t n, uint8_t* line, uint32_t x0,
               uint32_t y, bool dither) noexcept {
  const bool d = dither && pixel_format_ditherable(f);
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t x = x0 + i;
    pack_pixel(f, line, x, src[i], d ? dither_threshold(x, y) : kRoundThreshold);
  }
}

void fill_span(PixelFormat f, PixelRgb8 c, uint32_t n, uint8_t* line, uint32_t x0, uint32_t y,
               bool dither) noexcept {
  const bool d = dither && pixel_format_ditherable(f);
  if (!d && n > 0) {
    // Pack once, then replicate the bytes (whole-byte formats only).
    const uint32_t bpp = bits_per_pixel(f);
    if (bpp == 16) {
      pack_pixel(f, line, x0, c, kRoundThreshold);
      const uint8_t b0 = line[2u * x0], b1 = line[2u * x0 + 1u];
      uint8_t* p = line + 2u * x0;
      for (uint32_t i = 1; i < n; ++i) {
        p[2u * i] = b0;
        p[2u * i + 1u] = b1;
      }
      return;
    }
    if (bpp >= 8) {
      const uint32_t bytes = bpp / 8u;
      pack_pixel(f, line, x0, c, kRoundThreshold);
      const uint8_t* first = line + bytes * x0;
      for (uint32_t i = 1; i < n; ++i) __builtin_memcpy(line + bytes * (x0 + i), first, bytes);
      return;
    }
  }
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t x = x0 + i;
    pack_pixel(f, line, x, c, d ? dither_threshold(x, y) : kRoundThreshold);
  }
}

PixelRgb8 unpack_pixel(PixelFormat f, const uint8_t* line, uint32_t x) noexcept {
  auto e5 = [](uint32_t v) { return u8((v << 3) | (v >> 2)); };
  auto e6 = [](uint32_t v) { return u8((v << 2) | (v >> 4)); };
  switch (f) {
    case PixelFormat::rgb565_be:
    case PixelFormat::rgb565_le:
    case PixelFormat::bgr565_be:
    case PixelFormat::bgr565_le: {
      const uint8_t* p = line + 2u * x;
      const bool be = f == PixelFormat::rgb565_be || f == PixelFormat::bgr565_be;
      const uint32_t v = be ? (uint32_t{p[0]} << 8) | p[1] : (uint32_t{p[1]} << 8) | p[0];
      const uint8_t hi = e5(v >> 11), mid = e6((v >> 5) & 63u), lo = e5(v & 31u);
      const bool rgb = f == PixelFormat::rgb565_be || f == PixelFormat::rgb565_le;
      return rgb ? PixelRgb8{hi, mid, lo} : PixelRgb8{lo, mid, hi};
    }
    case PixelFormat::rgb666: {
      const uint8_t* p = line + 3u * x;
      return {e6(uint32_t{p[0]} >> 2), e6(uint32_t{p[1]} >> 2), e6(uint32_t{p[2]} >> 2)};
    }
    case PixelFormat::rgb888: {
      const uint8_t* p = line + 3u * x;
      return {p[0], p[1], p[2]};
    }
    case PixelFormat::xrgb8888: {
      const uint8_t* p = line + 4u * x;
      return {p[2], p[1], p[0]};
    }
    case PixelFormat::grey4: {
      const uint32_t b = line[x >> 1];
      const uint8_t g = u8(((x & 1u) == 0u ? (b >> 4) : (b & 15u)) * 17u);
      return {g, g, g};
    }
    case PixelFormat::mono1: {
      const uint8_t g = (line[x >> 3] & (0x80u >> (x & 7u))) != 0 ? 255 : 0;
      return {g, g, g};
    }
  }
  return {0, 0, 0};
}

}  // namespace fixel
