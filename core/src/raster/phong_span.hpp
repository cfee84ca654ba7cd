// Phong spans: forward-differenced dots and |N|^2 along the run, one rsqrt a pixel (the fast
// path, one light in registers), or the general model per pixel.
// Part of the span loop's one translation unit (raster/span.cpp includes it): internal
// linkage, so that the writers and evaluators inline into the span loops.
#pragma once

#include "span_writers.hpp"
#include "fixel/config.hpp"  // FIXEL_CONFIG_SHADING_PHONG
#include "fixel/lighting.hpp"
#include "fixel/rsqrt.hpp"

namespace fixel {
namespace {

// The interpolated normal along a run: u(i) = u0 + i du, from the entry's normal planes
// (raster_active.hpp): components < 2^29 at covered pixels, and so the step too when the run
// has a second pixel (0 otherwise).
struct NormalRun {
  int32_t u0[3], du[3];
  int64_t dudu;  // du.du (modulo 2^64), from the entry
};

// Written out per component (-O2 does not unroll 3-trip loops; this runs once per span).
inline NormalRun normal_run(const ActiveTriangle& a, int32_t y, int32_t x0, int32_t n) noexcept {
  const Plane* p = a.v.phong.normal;
  auto at = [&](int c) __attribute__((always_inline)) {  // mod 2^32; a call a component at -Os
    return static_cast<int32_t>(plane_at(p[c], a, x0, y));
  };
  if (n <= 1) return {{at(0), at(1), at(2)}, {0, 0, 0}, 0};
  const uint64_t dd = (uint64_t{a.v.phong.dudu_hi} << 32) | a.v.phong.dudu_lo;
  return {{at(0), at(1), at(2)}, {p[0].dx, p[1].dx, p[2].dx}, static_cast<int64_t>(dd)};
}

// The cosines' common factor at one pixel, from |u|^2 (Q60, u in Q30 units): with the even
// shift k that puts |u|^2 << k in [2^62, 2^64), u' = u 2^(k/2) has |u'| in [2^31, 2^32), so
// a dot d = u.l (Q60, |l| = 1 in Q2.30) gives d' = d 2^(k/2) >> 32 = d >> shift with
// |d'| <= |l| <= 2^30 + 2 and 30 significant bits, and cos = d' mant / 2^29 in Q2.30.
struct CosScale {
  int32_t mant;  // 2^61 / |u'| (rsqrt_mant_q29 of the top 32 bits of |u'|^2); 0: no direction
  int shift;     // 32 - k / 2, in [2, 30]
};
__attribute__((always_inline)) inline CosScale cos_scale(int64_t len2_q60) noexcept {
  const uint64_t x = static_cast<uint64_t>(len2_q60);
  // Covered pixels have |u|^2 < 3 * 2^58 (components < 2^29). Below 4 (or negative: a
  // modular difference on a degenerate entry) or from 2^60 on there is no usable direction:
  // every cosine is 0 (mant 0).
  if (x - 4u >= (uint64_t{1} << 60) - 4u) return {0, 2};
#if FIXEL_64BIT
  const int k = clz64(x) & ~1;  // [4, 60]
  const uint32_t top = static_cast<uint32_t>((x << k) >> 32);
#else  // the same on 32-bit halves (no 64-bit shift by a variable: a library call on M0)
  const uint32_t hi = static_cast<uint32_t>(x >> 32), lo = static_cast<uint32_t>(x);
  int k = 0;
  uint32_t top = 0;
  if (hi != 0) {  // hi < 2^28: k in [4, 30]
    k = even_clz32(hi);
    top = (hi << k) | (lo >> (32 - k));
  } else {  // lo >= 4: k in [32, 60]
    const int k2 = even_clz32(lo);
    k = 32 + k2;
    top = lo << k2;
  }
#endif
  return {static_cast<int32_t>(rsqrt_mant_q29(top)), 32 - k / 2};
}
// cos_scale along a run: |u|^2 changes little from pixel to pixel, so on Cortex-M0 (no CLZ,
// no long multiply) the last shift k is kept while the high word stays in the band [2^(30-k), 2^(32-k)) that k
// normalises (one subtract and compare instead of the range checks and the leading-zero
// search; inside that band 2^32 <= |u|^2 < 2^60, so the range checks hold). The same
// CosScale as cos_scale for every input. Elsewhere cos_scale itself: with a CLZ instruction
// the band costs more than it saves (S1 Phong, Cortex-M3 +1.7 instructions a pixel with it,
// x86-64 +9.3; Cortex-M0 -Os -15).
struct CosScaler {
#if FIXEL_64BIT || !FIXEL_ARM_BASELINE
  __attribute__((always_inline)) CosScale operator()(int64_t len2_q60) noexcept { return cos_scale(len2_q60); }
#else
  uint32_t band = 0;  // 2^(30 - k), the least high word that k normalises; 0: none yet
  int k = 0;
  int shift = 0;      // 32 - k / 2
  __attribute__((always_inline)) CosScale operator()(int64_t len2_q60) noexcept {
    const uint64_t x = static_cast<uint64_t>(len2_q60);
    const uint32_t hi = static_cast<uint32_t>(x >> 32), lo = static_cast<uint32_t>(x);
    if (hi - band >= 3 * band) {  // outside [band, 4 band): a new shift, or none
      if (hi == 0 || hi >= (1u << 28)) return cos_scale(len2_q60);
      k = even_clz32(hi);  // [4, 26]
      band = 1u << (30 - k);
      shift = 32 - k / 2;
    }
    return {static_cast<int32_t>(rsqrt_mant_q29((hi << k) | (lo >> (32 - k)))), shift};
  }
#endif
};

// dot / |u| in Q2.30 (rounded half up) for a dot (Q60) of u with a unit Q2.30 vector. A dot
// outside |u| |l| (a degenerate entry) gives some value modulo 2^32, without UB.
__attribute__((always_inline)) inline int32_t cos_at(int64_t dot_q60, CosScale s) noexcept {
  const int32_t d = static_cast<int32_t>(low32_shr(static_cast<uint64_t>(dot_q60), s.shift));
#if FIXEL_CONFIG_SHADING_PHONG
  return smul_round_shr<29>(d, s.mant);
#else  // the same value; without Phong spans only span_cos_q30 gets here, and its 64-bit
       // product keeps smul32_wide_portable out of line for depth_step in this translation
       // unit (inlined there, the minimal Cortex-M0 image's core text grows 124 bytes)
  return static_cast<int32_t>((smul32_wide(d, s.mant) + (int64_t{1} << 28)) >> 29);
#endif
}

// Modular int64 arithmetic for the forward differences below. The normal's components are
// int32 (< 2^29 at the run's pixels), so every product is one exact 32x32->64 multiply
// (smul32_wide: no __aeabi_lmul on Cortex-M0) and every dot and |u|^2 used fits int64, but
// the differences need not: on a degenerate entry |du| reaches 2^31 and du.du 3 * 2^62
// (found by fuzz.raster). Modular sums are exact wherever the value used is in range.
inline int64_t wrap_add(int64_t a, int64_t b) noexcept {
  return static_cast<int64_t>(static_cast<uint64_t>(a) + static_cast<uint64_t>(b));
}
inline int64_t wrap_dot(const int32_t u[3], const int32_t v[3]) noexcept {
  return wrap_add(wrap_add(smul32_wide(u[0], v[0]), smul32_wide(u[1], v[1])), smul32_wide(u[2], v[2]));
}

__attribute__((always_inline)) inline int64_t dot_q30(const int32_t u[3], const Vec3<Q2_30>& l) noexcept {
  const int32_t v[3] = {l.x.raw, l.y.raw, l.z.raw};
  return wrap_dot(u, v);
}

// 1 - N.H for Blinn, modulo 2^32 (no overflow when a degenerate entry's cosine is far out).
__attribute__((always_inline)) inline int32_t blinn_u_q30(int32_t nh_q30) noexcept {
  return static_cast<int32_t>((1u << 30) - static_cast<uint32_t>(nh_q30));
}

// One light, the common case: the same arithmetic as the loop below with every difference in
// a register (the general loop keeps them in arrays).
template <bool kBlinn, class W>
void shade_phong_one_light(const FastShading& fs, const NormalRun& run, int32_t x0, int32_t x1,
                           const W& out) noexcept {
  const FastLight& lt = fs.light[0];
  const SpecCursor spec = fs.spec->cursor();
  int64_t dl = dot_q30(run.u0, lt.l);
  int64_t dx = dot_q30(run.u0, kBlinn ? lt.h : fs.v);  // N.H (Blinn) or N.V (Phong)
  int64_t uu = wrap_dot(run.u0, run.u0);
  // The differences only when there is a second pixel (slivers give many one-pixel spans).
  int64_t ddl = 0, ddx = 0, d1 = 0, d2 = 0;
  if (x1 - x0 > 1) {
    ddl = dot_q30(run.du, lt.l);
    ddx = dot_q30(run.du, kBlinn ? lt.h : fs.v);
    const int64_t udu = wrap_dot(run.u0, run.du);
    d1 = wrap_add(wrap_add(udu, udu), run.dudu);
    d2 = wrap_add(run.dudu, run.dudu);
  }
  const uint32_t b0 = fs.base8[0], b1 = fs.base8[1], b2 = fs.base8[2];
  const int32_t cl_spec = kBlinn ? 0 : fs.cl_spec;  // Phong: no specular below (FastShading)
  CosScaler scale;
  for (int32_t x = x0;;) {
    uint32_t c[3] = {b0, b1, b2};  // U8.16
    // N.L <= 0 gives cos <= 0: no rsqrt is needed for the base alone.
    if (dl > 0) {
      const CosScale s = scale(uu);
      const int32_t cl = cos_at(dl, s);
      if (cl > 0) {
        add_diffuse8(c, lt, cl);
        if (cl >= cl_spec) {
          const int32_t cx = cos_at(dx, s);
          const uint32_t sp =
              kBlinn ? spec(blinn_u_q30(cx)) : spec(phong_u_wide(cl, cx, lt.lv_q30));
          if (sp != 0) add_specular8(c, lt, sp);
        }
      }
    }
    finish8(c);
    out.put(x, c[0], c[1], c[2]);
    if (++x == x1) break;
    // Step to x (never past the run's last pixel: the bounds hold only inside).
    dl = wrap_add(dl, ddl);
    dx = wrap_add(dx, ddx);
    uu = wrap_add(uu, d1);
    d1 = wrap_add(d1, d2);
  }
}

// Not inlined into shade_span: its registers and frame would burden the Gouraud case there
// (S1 Gouraud +5 instructions a pixel on the host when it was).
template <class W>
__attribute__((noinline)) void shade_phong_fast(const SpanContext& c, const ActiveTriangle& a, int32_t y,
                                                int32_t x0, int32_t x1, const W& out) noexcept {
  const FastShading& fs = *c.fast;
  const int32_t n = x1 - x0;
  const NormalRun run = normal_run(a, y, x0, n);
  const bool blinn = fs.model == SpecularModel::blinn;
  const int nl = fs.count;
  if (nl == 1) {
    if (blinn) {
      shade_phong_one_light<true>(fs, run, x0, x1, out);
    } else {
      shade_phong_one_light<false>(fs, run, x0, x1, out);
    }
    return;
  }
  // Forward differences, exact in int64: dots are linear, |u|^2 quadratic.
  int64_t dl[kMaxLights], ddl[kMaxLights], dh[kMaxLights], ddh[kMaxLights];
  for (int i = 0; i < nl; ++i) {
    dl[i] = dot_q30(run.u0, fs.light[i].l);
    ddl[i] = dot_q30(run.du, fs.light[i].l);
    if (blinn) {
      dh[i] = dot_q30(run.u0, fs.light[i].h);
      ddh[i] = dot_q30(run.du, fs.light[i].h);
    }
  }
  int64_t dv = dot_q30(run.u0, fs.v), ddv = dot_q30(run.du, fs.v);
  int64_t uu = wrap_dot(run.u0, run.u0);
  const int64_t udu = wrap_dot(run.u0, run.du);
  int64_t d1 = wrap_add(wrap_add(udu, udu), run.dudu);
  const int64_t d2 = wrap_add(run.dudu, run.dudu);
  const SpecCursor spec = fs.spec->cursor();
  const uint32_t b0 = fs.base8[0], b1 = fs.base8[1], b2 = fs.base8[2];
  CosScaler scale;
  for (int32_t x = x0; x < x1; ++x) {
    if (x != x0) {  // step to x (never past the run's last pixel: the bounds hold only inside)
      for (int i = 0; i < nl; ++i) {
        dl[i] = wrap_add(dl[i], ddl[i]);
        if (blinn) dh[i] = wrap_add(dh[i], ddh[i]);
      }
      dv = wrap_add(dv, ddv);
      uu = wrap_add(uu, d1);
      d1 = wrap_add(d1, d2);
    }
    const CosScale s = scale(uu);
    uint32_t acc[3] = {b0, b1, b2};  // U8.16
    const int32_t nv = blinn ? 0 : cos_at(dv, s);
    for (int i = 0; i < nl; ++i) {
      const int32_t cl = cos_at(dl[i], s);
      if (cl > 0) {
        const FastLight& lt = fs.light[i];
        add_diffuse8(acc, lt, cl);
        const uint32_t sp =
            blinn ? spec(blinn_u_q30(cos_at(dh[i], s))) : spec(phong_u_wide(cl, nv, lt.lv_q30));
        if (sp != 0) add_specular8(acc, lt, sp);
      }
    }
    finish8(acc);
    out.put(x, acc[0], acc[1], acc[2]);
  }
}

// Eye position of the centre of pixel (x, y) at depth z (near / w, Q0.28).
Vec3<Q16_16> eye_at_pixel(const Viewport& vp, int32_t x, int32_t y, int32_t z) noexcept {
  // The same integers as the plain 64-bit expressions, without library products or
  // divisions where the operands fit 32 bits (always, for depths on screen).
  const int64_t w = z > 0 ? div64_den32(int64_t{vp.near_plane.raw} << 28, z) : vp.far_plane.raw;
  // (x + 0.5 - W/2) w / f = (2x + 1 - W) w 2^15 / f.raw in Q16.
  const int64_t f = vp.focal_px.raw;
  auto times_w = [w](int32_t c) {
    return (w >= INT32_MIN && w <= INT32_MAX ? smul32_wide(c, static_cast<int32_t>(w)) : c * w) * 32768;
  };
  const int64_t ex = div_round64_den32(times_w(2 * x + 1 - vp.width), f);
  const int64_t ey = div_round64_den32(times_w(vp.height - 2 * y - 1), f);
  return {Q16_16::from_raw(saturate<int32_t>(ex)), Q16_16::from_raw(saturate<int32_t>(ey)),
          Q16_16::from_raw(saturate<int32_t>(-w))};
}

void shade_phong_general(const SpanContext& c, const ActiveTriangle& a, int32_t y, int32_t x0,
                         int32_t x1, uint8_t* line) noexcept {
  if constexpr (!config::kGeneralLighting) return;  // every object is fast: render refuses the rest
  const NormalRun run = normal_run(a, y, x0, x1 - x0);
  using Raw = Fixed<int32_t, 30>;
  int64_t u[3] = {run.u0[0], run.u0[1], run.u0[2]};  // |u| < 2^31 per component
  for (int32_t x = x0; x < x1; ++x) {
    // |u| < 2^31 per component: halve into int32 (direction only).
    const Vec3<Raw> v{Raw::from_raw(static_cast<int32_t>(u[0] >> 1)),
                      Raw::from_raw(static_cast<int32_t>(u[1] >> 1)),
                      Raw::from_raw(static_cast<int32_t>(u[2] >> 1))};
    const Vec3<Q2_30> nrm = normalize(v);
    const Vec3<Q16_16> p = eye_at_pixel(*c.vp, x, y, depth_at(a, x));
    const Rgb15 s = shade(*c.material, *c.env, nrm, p);
    pack_pixel(c.format, line, static_cast<uint32_t>(x), {to_8bit(s.r), to_8bit(s.g), to_8bit(s.b)},
               threshold(c, x, y));
    for (int k = 0; k < 3; ++k) u[k] += run.du[k];
  }
}

}  // namespace
}  // namespace fixel
