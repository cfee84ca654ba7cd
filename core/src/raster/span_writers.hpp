// Pixel writers of the span loops: one store per pixel into the line (16-bit formats through
// per-channel tables, RGB888 directly, the rest through pack_pixel), the format switch
// hoisted out of the pixel loop.
// Part of the span loop's one translation unit (raster/span.cpp includes it): internal
// linkage, so that the writers and evaluators inline into the span loops.
#pragma once

#include "fixel/dither.hpp"
#include "fixel/pixel_format.hpp"
#include "fixel/raster_span.hpp"

namespace fixel {
namespace {

// Pixel stores into the line: every 16-bit pixel of a line is 2-byte aligned (lines start
// 8-byte aligned in the band, strides are even), so these are single STRH / STR even on
// Cortex-M0, which has no unaligned access (there memcpy would be a library call a pixel).
typedef uint16_t __attribute__((may_alias)) alias_u16;
typedef uint32_t __attribute__((may_alias)) alias_u32;
inline void store16(uint8_t* p, uint16_t v) noexcept { *reinterpret_cast<alias_u16*>(p) = v; }
inline void store32(uint8_t* p, uint32_t v) noexcept { *reinterpret_cast<alias_u32*>(p) = v; }

inline uint32_t threshold(const SpanContext& c, int32_t x, int32_t y) noexcept {
  return c.dither ? dither_threshold(static_cast<uint32_t>(x), static_cast<uint32_t>(y))
                  : kRoundThreshold;
}

// 8-bit -> 5/6-bit round-to-nearest tables (exactly quantize8 with kRoundThreshold).
struct QuantLut {
  uint8_t v[256];
};
constexpr QuantLut make_lut(uint32_t levels_minus_1) noexcept {
  QuantLut l{};
  for (uint32_t i = 0; i < 256; ++i) l.v[i] = static_cast<uint8_t>(quantize8(i, levels_minus_1, kRoundThreshold));
  return l;
}
constexpr QuantLut kQ5 = make_lut(31);
constexpr QuantLut kQ6 = make_lut(63);

// Pixel writers for the span loops: the format switch is hoisted out of the pixel loop.
// Undithered 16-bit formats (the common panel case) and RGB888 are written directly; every
// other case goes through pack_pixel.
// The four 16-bit formats: each 8-bit channel's share of the output value, rounded to
// 5/6 bits (exactly quantize8 with kRoundThreshold), shifted into place and byte-ordered
// for a native 16-bit store, so a pixel is three loads, two ORs and one store.
// One array, red then green then blue (256 entries each), so that the pixel loop indexes all
// three from one base register: Cortex-M0 has eight low registers, and with three table
// bases its Gouraud loop spilled (29 instructions a pixel).
struct Lut565 {
  uint16_t v[3 * 256];
  constexpr uint16_t r(uint32_t i) const noexcept { return v[i]; }
  constexpr uint16_t g(uint32_t i) const noexcept { return v[256 + i]; }
  constexpr uint16_t b(uint32_t i) const noexcept { return v[512 + i]; }
};
constexpr uint16_t to_memory_order(uint32_t v, bool big_endian) noexcept {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
  const bool swap = !big_endian;
#else
  const bool swap = big_endian;
#endif
  return static_cast<uint16_t>(swap ? ((v >> 8) | (v << 8)) & 0xFFFFu : v);
}
constexpr Lut565 make_565(bool big_endian, bool bgr) noexcept {
  Lut565 l{};
  for (uint32_t i = 0; i < 256; ++i) {
    const uint32_t q5 = kQ5.v[i], q6 = kQ6.v[i];
    l.v[i] = to_memory_order(bgr ? q5 : q5 << 11, big_endian);
    l.v[256 + i] = to_memory_order(q6 << 5, big_endian);
    l.v[512 + i] = to_memory_order(bgr ? q5 << 11 : q5, big_endian);
  }
  return l;
}
// Indexed by PixelFormat (rgb565_be, rgb565_le, bgr565_be, bgr565_le are 0..3).
static_assert(static_cast<int>(PixelFormat::rgb565_be) == 0 && static_cast<int>(PixelFormat::rgb565_le) == 1 &&
                  static_cast<int>(PixelFormat::bgr565_be) == 2 && static_cast<int>(PixelFormat::bgr565_le) == 3,
              "kLut565 is indexed by the 16-bit formats' enum values");
// Without the BGR565 family (fixel/config.hpp) only the RGB565 tables: 3 KB less flash.
constexpr int kLut565Count = config::kFormatBgr565 ? 4 : 2;
constexpr Lut565 kLut565[kLut565Count] = {make_565(true, false), make_565(false, false)
#if FIXEL_CONFIG_FORMAT_BGR565
                                          , make_565(true, true), make_565(false, true)
#endif
};

struct Writer565 {
  uint8_t* line;
  const Lut565* lut;
  __attribute__((always_inline)) void put(int32_t x, uint32_t r, uint32_t g, uint32_t b) const noexcept {
    const uint16_t v = static_cast<uint16_t>(lut->r(r) | lut->g(g) | lut->b(b));
    store16(line + 2 * x, v);
  }
  // n >= 1 pixels from x: channels 8.16 (+ 0.5 folded in) stepped linearly. The values stay in
  // [0, 256 << 16) (shade_gouraud), so unsigned modular steps are exact and index directly;
  // green and blue carry their table's offset (256 and 512 entries) in the integer part.
  void run(int32_t x, int32_t n, uint32_t r, uint32_t g, uint32_t b, uint32_t dr, uint32_t dg,
           uint32_t db) const noexcept {
    const uint16_t* t = lut->v;
    g += 256u << 16;
    b += 512u << 16;
    uint8_t* p = line + 2 * x;
    uint8_t* const end = p + 2 * n;
#if !defined(__OPTIMIZE_SIZE__)
    // Two pixels a trip where the build optimises for speed (one pointer step and one test
    // for two pixels); at -Os the plain loop.
    if ((n & 1) != 0) {
      store16(p, static_cast<uint16_t>(t[r >> 16] | t[g >> 16] | t[b >> 16]));
      r += dr;
      g += dg;
      b += db;
      p += 2;
    }
    for (; p != end; p += 4) {
      store16(p, static_cast<uint16_t>(t[r >> 16] | t[g >> 16] | t[b >> 16]));
      store16(p + 2, static_cast<uint16_t>(t[(r + dr) >> 16] | t[(g + dg) >> 16] | t[(b + db) >> 16]));
      r += 2 * dr;
      g += 2 * dg;
      b += 2 * db;
    }
#else
    do {  // n >= 1 (every caller): the test at the bottom, one branch a pixel
      const uint16_t v = static_cast<uint16_t>(t[r >> 16] | t[g >> 16] | t[b >> 16]);
      store16(p, v);
      r += dr;
      g += dg;
      b += db;
      p += 2;
    } while (p != end);
#endif
  }
};

// The generic linear run for the writers without a specialised one.
template <class W>
inline void run_of(const W& out, int32_t x, int32_t n, uint32_t r, uint32_t g, uint32_t b, uint32_t dr,
                   uint32_t dg, uint32_t db) noexcept {
  for (int32_t i = 0; i < n; ++i) {
    out.put(x + i, r >> 16, g >> 16, b >> 16);
    r += dr;
    g += dg;
    b += db;
  }
}
inline void run_of(const Writer565& out, int32_t x, int32_t n, uint32_t r, uint32_t g, uint32_t b,
                   uint32_t dr, uint32_t dg, uint32_t db) noexcept {
  out.run(x, n, r, g, b, dr, dg, db);
}
struct Writer888 {
  uint8_t* line;
  void put(int32_t x, uint32_t r, uint32_t g, uint32_t b) const noexcept {
    uint8_t* p = line + 3 * x;
    p[0] = static_cast<uint8_t>(r);
    p[1] = static_cast<uint8_t>(g);
    p[2] = static_cast<uint8_t>(b);
  }
};
struct WriterAny {
  const SpanContext* c;
  uint8_t* line;
  int32_t y;
  void put(int32_t x, uint32_t r, uint32_t g, uint32_t b) const noexcept {
    pack_pixel(c->format, line, static_cast<uint32_t>(x),
               {static_cast<uint8_t>(r), static_cast<uint8_t>(g), static_cast<uint8_t>(b)},
               threshold(*c, x, y));
  }
};

}  // namespace
}  // namespace fixel
