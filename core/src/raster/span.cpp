// The span loop (raster_span.hpp): depth along a row, flat runs, the span context and
// shade_span's dispatch to the Gouraud and Phong loops. One translation unit: the pixel
// writers (span_writers.hpp) and the loops (gouraud_span.hpp, phong_span.hpp) are internal
// headers included here.
#include "fixel/raster_span.hpp"

#include <stddef.h>

#include "fixel/recip.hpp"
#include "fixel/rsqrt.hpp"

#include "gouraud_span.hpp"
#include "phong_span.hpp"
#include "span_writers.hpp"

namespace fixel {

uint32_t span_rsqrt_mant(uint32_t u) noexcept {
  return rsqrt_mant_q29(u);
}
int32_t span_cos_q30(int64_t dot_q60, int64_t len2_q60) noexcept {
  return cos_at(dot_q60, cos_scale(len2_q60));
}

int32_t depth_at(const ActiveTriangle& a, int32_t x) noexcept {
  int64_t e[3];
  edge_values(a, x, e);
  int64_t num = 0, den = 0;
  for (int k = 0; k < 3; ++k) {
    num += smul64x32(e[k], a.z[k].raw);
    den += e[k];
  }
  // den = area2 (< 2^32 for any triangle a target holds): a 64 / 32 division, exact.
  return den > 0 ? saturate<int32_t>(div64_den32(num, den)) : 0;
}

int32_t depth_step(const ActiveTriangle& a) noexcept {
  int64_t e[3];
  int32_t de[3];
  edge_values(a, 0, e);
  edge_steps(a, de);
  const int64_t area = e[0] + e[1] + e[2];  // sum of the edge functions: area2 everywhere
  int64_t dz = 0;
  for (int k = 0; k < 3; ++k) dz += smul32_wide(de[k], static_cast<int32_t>(a.z[k].raw));  // z <= 2^28
  return area > 0 ? saturate<int32_t>(div_round64_den32(dz, area)) : 0;
}

void fill_run(PixelFormat f, bool dither, PixelRgb8 c, int32_t y, int32_t x0, int32_t x1,
              uint8_t* line) noexcept {
  if (x1 <= x0) return;
  if (static_cast<int>(f) < kLut565Count && !dither) {  // the 16-bit formats (kLut565's order)
    const Lut565& l = kLut565[static_cast<int>(f)];
    const uint16_t v = static_cast<uint16_t>(l.r(c.r) | l.g(c.g) | l.b(c.b));
    uint8_t* p = line + 2 * x0;
    uint8_t* const end = line + 2 * x1;
    if ((reinterpret_cast<uintptr_t>(p) & 2u) != 0 && p != end) {  // to a 4-byte boundary
      store16(p, v);
      p += 2;
    }
    const uint32_t vv = uint32_t{v} | (uint32_t{v} << 16);  // two pixels, either byte order
#if defined(__OPTIMIZE_SIZE__)
    for (; end - p >= 4; p += 4) store32(p, vv);  // the smaller loop (Cortex-M0 -Os: 4 bytes)
#else
    // The pairs end where a whole number of them does: one compare a pair, not a subtraction.
    uint8_t* const pairs_end = p + ((end - p) & ~static_cast<ptrdiff_t>(3));
    for (; p != pairs_end; p += 4) store32(p, vv);
#endif
    if (p != end) store16(p, v);
    return;
  }
  fill_span(f, c, static_cast<uint32_t>(x1 - x0), line, static_cast<uint32_t>(x0),
            static_cast<uint32_t>(y), dither);
}

// RGB888 has its own pixel writer where the build optimises for speed; at -Os (the Cortex-M0
// build, whose panels take 16-bit pixels) it goes through pack_pixel instead, which keeps
// one Gouraud and one Phong span loop (about 2.8 KB) out of the code.
#if defined(__OPTIMIZE_SIZE__)
constexpr bool kWriter888 = false;
#else
constexpr bool kWriter888 = true;
#endif

SpanContext make_span_context(PixelFormat format, bool dither, bool affine, const Viewport* vp,
                              const Material* material, const LightingEnv* env,
                              const FastShading* fast) noexcept {
  SpanContext c{format, dither, affine, vp, material, env, fast, SpanWriter::any, nullptr};
  if (bits_per_pixel(format) == 16 && !dither && static_cast<int>(format) < kLut565Count) {
    c.writer = SpanWriter::rgb16;
    c.lut = &kLut565[static_cast<int>(format)];
  } else if (kWriter888 && format == PixelFormat::rgb888) {
    c.writer = SpanWriter::rgb888;
  }
  return c;
}

namespace {

// Every span but those of shade_span's own lanes (below).
#if !defined(__OPTIMIZE_SIZE__)
__attribute__((noinline))
#endif
uint32_t shade_span_general(const SpanContext& c, const ActiveTriangle& a, int32_t y, int32_t x0,
                            int32_t x1, uint8_t* line) noexcept {
  if (x1 <= x0) return 0;
  const Lut565* lut = static_cast<const Lut565*>(c.lut);
  switch (static_cast<Shading>(a.shading)) {
    // A mode compiled out (fixel/config.hpp) never gets here (the renderer refuses its
    // scene); `if constexpr` keeps its span loops out of the link.
    case Shading::flat:
      if constexpr (config::kShadingFlat) fill_run(c.format, c.dither, a.v.flat, y, x0, x1, line);
      break;
    case Shading::gouraud:
      if constexpr (!config::kShadingGouraud) {
      } else if (c.writer == SpanWriter::rgb16) {
        shade_gouraud(a, y, x0, x1, Writer565{line, lut});
      } else if (c.writer == SpanWriter::rgb888) {
        if constexpr (kWriter888) shade_gouraud(a, y, x0, x1, Writer888{line});
      } else {
        shade_gouraud(a, y, x0, x1, WriterAny{&c, line, y});
      }
      break;
    case Shading::phong:
      if constexpr (!config::kShadingPhong) {
      } else if (c.fast != nullptr) {
        if (c.writer == SpanWriter::rgb16) {
          shade_phong_fast(c, a, y, x0, x1, Writer565{line, lut});
        } else if (c.writer == SpanWriter::rgb888) {
          if constexpr (kWriter888) shade_phong_fast(c, a, y, x0, x1, Writer888{line});
        } else {
          shade_phong_fast(c, a, y, x0, x1, WriterAny{&c, line, y});
        }
      } else {
        shade_phong_general(c, a, y, x0, x1, line);
      }
      break;
  }
  return static_cast<uint32_t>(x1 - x0);
}

#if !defined(__OPTIMIZE_SIZE__)
__attribute__((noinline)) uint32_t phong16_fast(const SpanContext& c, const ActiveTriangle& a, int32_t y,
                                                int32_t x0, int32_t x1, uint8_t* line) noexcept {
  if (x1 <= x0) return 0;
  shade_phong_fast(c, a, y, x0, x1, Writer565{line, static_cast<const Lut565*>(c.lut)});
  return static_cast<uint32_t>(x1 - x0);
}
#endif

}  // namespace

// Where the build optimises for speed, shade_span takes two lanes itself before the general
// path: fast Phong into a 16-bit line by a tail call to phong16_fast (no frame set up on the
// way; tested first, it cost S1 Gouraud least on Cortex-M3), and the common Gouraud span
// (a 16-bit line, the entry's common shift, one segment) in shade_span's own small frame.
// At -Os (Cortex-M0) the Gouraud lane would be a second copy of the short loop, so there
// every span goes through shade_span_general.
uint32_t shade_span(const SpanContext& c, const ActiveTriangle& a, int32_t y, int32_t x0,
                    int32_t x1, uint8_t* line) noexcept {
#if !defined(__OPTIMIZE_SIZE__)
  if (config::kShadingPhong && a.shading == static_cast<uint8_t>(Shading::phong) && c.fast != nullptr &&
      c.writer == SpanWriter::rgb16)
    return phong16_fast(c, a, y, x0, x1, line);
  if (x1 <= x0) return 0;
  const int32_t n = x1 - x0;
  if (config::kShadingGouraud && a.shading == static_cast<uint8_t>(Shading::gouraud) &&
      c.writer == SpanWriter::rgb16 && a.d_shift != kNoDShift && n <= kGouraudSegment) {
    shade_gouraud_short(a, y, x0, n, Writer565{line, static_cast<const Lut565*>(c.lut)});
    return static_cast<uint32_t>(n);
  }
#endif
  return shade_span_general(c, a, y, x0, x1, line);
}

}  // namespace fixel
