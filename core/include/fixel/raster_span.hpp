// The span loop of the scanline renderer: row spans of active triangles, their depth, and
// the shading of each run of pixels that one triangle won. Owns: active_span, depth_at,
// SpanContext and shade_span (flat, Gouraud and Phong, perspective-correct or affine).
//
// Interpolation: at a pixel centre p, E_k(p) / area2 are the screen-space barycentrics of
// vertex k; with z_k = near / w_k the perspective-correct weights are E_k z_k / sum(E_j z_j).
//  - the E_k of a row come from the entry's edge walks (edge_values), exactly;
//  - depth (only where spans overlap): near / w is affine in screen space, so z(p) =
//    sum(E_k z_k) / sum(E_k) exactly at the first pixel of a span, then stepped by
//    depth_step (Q0.28, rounded) per pixel;
//  - Gouraud: the colour is N_c / D from the entry's planes (raster_active.hpp), exact
//    (perspective-correct) at the first and last pixel of the span and every
//    kGouraudSegment pixels between (one reciprocal of D, division-free on cores without a
//    divide instruction, fixel/recip.hpp), linear between them, 8 bits + 16 fraction bits
//    per channel; RGB565 without dithering goes through one 16-bit table per channel (three
//    loads, two ORs, one store a pixel);
//  - Phong: the unnormalised normal u = sum(lambda_k zeta_k n_k) is a plane (its scale is
//    irrelevant because it is renormalised), so N.L, N.H (or N.V) are linear along the row
//    and |u|^2 is quadratic: all three are forward-differenced exactly in int64 and only one
//    rsqrt per pixel remains (lighting_fast.hpp); one directional light has its own loop
//    with every difference in a register. Point lights or a local viewer fall back
//    to the general model with the eye position rebuilt from the pixel and its depth.
#pragma once

#include "fixel/lighting_fast.hpp"
#include "fixel/raster_active.hpp"

namespace fixel {

constexpr uint8_t kNoWinner = 0xFF;
constexpr int32_t kGouraudSegment = 16;

// UQ1.15 intensity (32768 = 1.0) to 8 bits, rounded half up.
constexpr uint8_t to_8bit(uint32_t c15) noexcept {
  const uint32_t v = (c15 * 255u + 16384u) >> 15;
  return static_cast<uint8_t>(v > 255u ? 255u : v);
}

// The Phong span loop's per-pixel primitives (for tests): 2^29 / sqrt(u / 2^32) for u in
// [2^30, 2^32) (Q1.29, relative error < 2.5e-9), and dot / |u| in Q2.30 from u.l (Q60, l a
// unit Q2.30 vector) and |u|^2 (Q60, < 2^60; outside [4, 2^60) the result is 0).
uint32_t span_rsqrt_mant(uint32_t u) noexcept;
int32_t span_cos_q30(int64_t dot_q60, int64_t len2_q60) noexcept;

// The triangle's row bounds on its current row, both clamped into [xmin, xmax] (branch-free):
// the covered pixels within [xmin, xmax) are [*lo, *hi), none when *lo >= *hi.
__attribute__((always_inline)) inline void clamped_row_bounds(const ActiveTriangle& a, int32_t xmin, int32_t xmax,
                                                              int32_t* lo, int32_t* hi) noexcept {
  int32_t l = 0, h = 0;
  row_bounds(a, &l, &h);
  *lo = l < xmin ? xmin : (l > xmax ? xmax : l);
  *hi = h < xmin ? xmin : (h > xmax ? xmax : h);
}

// Covered pixels [*x0, *x1) of the triangle on its current row, within [xmin, xmax).
__attribute__((always_inline)) inline bool active_span(const ActiveTriangle& a, int32_t xmin, int32_t xmax, int32_t* x0,
                        int32_t* x1) noexcept {
  int32_t lo = 0, hi = 0;
  clamped_row_bounds(a, xmin, xmax, &lo, &hi);
  if (lo >= hi) return false;
  *x0 = lo;
  *x1 = hi;
  return true;
}

// Depth (near / w, Q0.28) at the centre of pixel x of the current row (x inside the span).
int32_t depth_at(const ActiveTriangle& a, int32_t x) noexcept;
// Depth step per pixel along a row (Q0.28, rounded): sum(16 A_k z_k) / area2.
int32_t depth_step(const ActiveTriangle& a) noexcept;

enum class SpanWriter : uint8_t { rgb16, rgb888, any };  // how shade_span stores a pixel

struct SpanContext {
  PixelFormat format;
  bool dither;
  bool affine;
  const Viewport* vp;
  const Material* material;
  const LightingEnv* env;
  const FastShading* fast;  // null: general model per pixel
  SpanWriter writer;        // from format and dither (make_span_context)
  const void* lut;          // the 16-bit formats' channel tables (rgb16 only)
};

// The context for one object's spans, with the pixel writer chosen once.
SpanContext make_span_context(PixelFormat format, bool dither, bool affine, const Viewport* vp,
                              const Material* material, const LightingEnv* env,
                              const FastShading* fast) noexcept;

// Fills pixels [x0, x1) of row y with one colour (flat runs, background): fill_span with the
// undithered 16-bit formats packed once.
void fill_run(PixelFormat f, bool dither, PixelRgb8 c, int32_t y, int32_t x0, int32_t x1,
              uint8_t* line) noexcept;

// Shades pixels [x0, x1) of row y with triangle a into `line`; returns the number of
// pixels written by the shader (x1 - x0): the pixels_shaded statistic.
uint32_t shade_span(const SpanContext& ctx, const ActiveTriangle& a, int32_t y, int32_t x0,
                    int32_t x1, uint8_t* line) noexcept;

}  // namespace fixel
