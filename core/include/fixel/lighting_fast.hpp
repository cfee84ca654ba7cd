// fixel/lighting_fast.hpp: the per-pixel fast path of the lighting model for the span loop.
//
// Owns: FastShading / FastLight (the per-material, per-light setup, built once per object by
// make_fast_shading), the three inline per-pixel steps fast_begin, fast_add, fast_finish
// (UQ1.15 out: Gouraud vertices), and the span loops' 8-bit-scale steps base8_q16,
// add_diffuse8, add_specular8, finish8 (core/src/raster/phong_span.hpp, which has its own cosines).
// Valid for an infinite viewer and directional lights only (make_fast_shading returns false
// otherwise: use shade() from lighting.hpp). The result is the same model as shade().
//
// Intended span loop (h2's Phong mode): interpolate an unnormalised normal N' (any format),
// forward-difference dnl = N'.L_i, dnh = N'.H_i (Blinn) or dnv = N'.V (Phong) per light, and
// len2 = |N'|^2, then per pixel:
//   ScaleFactor r = rsqrt_q(len2, len2_frac);                 // 6 products, once per pixel
//   FastAccum acc = fast_begin(setup);
//   for each light i:
//     int32_t nl = mul_scale(dnl_i, dot_frac, r, 30);          // cos N.L, Q2.30
//     if (nl > 0) {
//       int32_t u = (blinn) ? (1 << 30) - mul_scale(dnh_i, dot_frac, r, 30)
//                           : phong_u_q30(nl, mul_scale(dnv, dot_frac, r, 30), light.lv_q30);
//       fast_add(acc, light, nl, setup.spec->lookup(u));
//     }
//   Rgb15 out = fast_finish(acc);
// Precision: fast_add uses cos as Q1.15 and Ip*K as UQ4.12 (16x16->32 products): <= 0.02/255
// per light and channel from the product rounding, plus the table error (<= 0.072/255) times
// Ip*Ks, plus the cosine (rsqrt 2e-8). make_fast_shading refuses Ip*Kd or Ip*Ks >= 8 (the
// error would approach 1/255 there; use shade()). Cost per light: 2 16x16 multiplies per
// channel, 1 table lookup, 1-2 mul_scale.
#pragma once

#include "fixel/lighting.hpp"

namespace fixel {

struct FastLight {
  Vec3<Q2_30> l;    // unit vector toward the light
  Vec3<Q2_30> h;    // Blinn half vector normalize(L + V) (zero if L = -V)
  int32_t lv_q30;   // L.V, for Phong: R.V = 2 (N.L)(N.V) - L.V
  uint16_t kd[3];   // Ip * Kd per channel, UQ4.12
  uint16_t ks[3];   // Ip * Ks per channel, UQ4.12
};

struct FastShading {
  uint32_t base[3];         // Ie + Ia Ka per channel, Q8.24 (>= 0)
  uint32_t base8[3];        // the same for the span loops: base8_q16(base), U8.16 + 0.5
  FastLight light[kMaxLights];
  uint8_t count;
  SpecularModel model;
  Vec3<Q2_30> v;            // the infinite viewer direction
  const SpecTable* spec;    // the material's table (required)
  int32_t cl_spec;          // Phong form, light 0: below this N.L (Q2.30) no N.V gives a
                            // specular term (the one-light span loop's early out)
};

// Builds the setup. Returns false (and leaves `out` unusable) if the viewer is local, a light
// is not directional, the material has no table, an Ip*K product is >= 8, or Ie + Ia Ka < 0.
bool make_fast_shading(const Material& m, const LightingEnv& env, FastShading& out) noexcept;

struct FastAccum {
  uint32_t c[3];  // Q8.24
};

inline FastAccum fast_begin(const FastShading& s) noexcept {
  return {{s.base[0], s.base[1], s.base[2]}};
}

// Adds one light: cos_nl_q30 = N.L (> 0), spec_q16 = table result (Q0.16). Written out per
// channel (the span loop's hottest code; -O2 does not unroll 3-trip loops).
inline uint32_t add_sat(uint32_t a, uint32_t t) noexcept {
  const uint32_t s = a + t;
  return s < t ? 0xFFFFFFFFu : s;
}
// N.L as Q1.15 (rounded, at most 1.0) and one channel's diffuse + specular term, Q8.24:
// UQ4.12 * Q1.15 = Q5.27 (< 2^31) -> Q8.24; UQ4.12 * Q0.16 = Q4.28 (< 2^32) -> Q8.24. With
// Ip*K < 8 (make_fast_shading) each term is < 2^28.
inline uint32_t cos_q15(int32_t cos_nl_q30) noexcept {
  const uint32_t c15 = (static_cast<uint32_t>(cos_nl_q30) + (1u << 14)) >> 15;
  return c15 > 32768u ? 32768u : c15;
}
inline uint32_t light_term(uint32_t kd, uint32_t ks, uint32_t c15, uint32_t spec_q16) noexcept {
  return ((kd * c15 + 4u) >> 3) + ((ks * spec_q16 + 8u) >> 4);
}
inline void fast_add(FastAccum& a, const FastLight& l, int32_t cos_nl_q30,
                     uint32_t spec_q16) noexcept {
  const uint32_t c15 = cos_q15(cos_nl_q30);
  a.c[0] = add_sat(a.c[0], light_term(l.kd[0], l.ks[0], c15, spec_q16));
  a.c[1] = add_sat(a.c[1], light_term(l.kd[1], l.ks[1], c15, spec_q16));
  a.c[2] = add_sat(a.c[2], light_term(l.kd[2], l.ks[2], c15, spec_q16));
}
inline Rgb15 fast_finish(const FastAccum& a) noexcept {
  auto q = [](uint32_t c) {
    const uint32_t v = (c >> 9) + ((c >> 8) & 1u);  // Q8.24 -> Q1.15, rounded half up
    return static_cast<uint16_t>(v > 32768u ? 32768u : v);
  };
  return {q(a.c[0]), q(a.c[1]), q(a.c[2])};
}

// The span loops' accumulate, in the 8-bit scale: a channel as U8.16 (255 << 16 is full
// intensity), so that the last step is a clamp and a shift. The factor 255 goes onto the two
// per-pixel scalars (cosine, specular) instead of the six per-channel coefficients, which
// stay the UQ4.12 of FastLight:
//   cos8_q9(c)  = round(cos 255 2^9)   <= 130561 (cos <= 1 + 2^-29)  - "U8.9 per unit Ip*K"
//   spec8_q9(s) = round(s 255 2^9 / 2^16) <= 130559
//   terms       kd cos8 >> 5 and ks spec8 >> 5: UQ4.12 * U8.9 = U8.21 (< 2^32 with
//                 Ip*K < 8) -> U8.16, each < 2^27, so a light adds < 2^28.
// Errors: each rounded scalar is within 2^-10 of a unit, times Ip*K < 8: <= 0.008/255 per
// term; the truncating shifts < 2^-16 each. With at most kMaxLights = 8 lights and the base
// below 2^25 the sum stays below 2^32: no saturation.
// cos_nl_q30 > 0.
__attribute__((always_inline)) inline uint32_t cos8_q9(int32_t cos_nl_q30) noexcept {
  return ((static_cast<uint32_t>(cos_nl_q30) >> 7) * 255u + (1u << 13)) >> 14;
}
__attribute__((always_inline)) inline uint32_t spec8_q9(uint32_t spec_q16) noexcept {
  return (spec_q16 * 255u + 64u) >> 7;
}
// Ie + Ia Ka (Q8.24) as U8.16 with the final rounding's + 0.5 folded in: b 255 / 256 =
// b - b / 256, rounded (a truncated b / 256 would bias every pixel by -0.002 / 255). Clamped
// to 2^25 first (every value >= 2^24 is 255 anyway): <= 2^25 - 2^17 + 2^15.
constexpr uint32_t base8_q16(uint32_t base_q24) noexcept {
  const uint32_t b = base_q24 > (1u << 25) ? 1u << 25 : base_q24;
  return b - ((b + 128u) >> 8) + (1u << 15);
}

// One light onto U8.16 channels, in two parts: the diffuse term for cos_nl_q30 = N.L (> 0),
// and the specular one for spec_q16 = the table result (Q0.16), which the span loops skip
// where it is 0 (most pixels: beyond the table's cut-off).
// Coefficients k (UQ4.12) times a U8.9 scalar, onto the channels.
__attribute__((always_inline)) inline void add_terms8(uint32_t c[3], const uint16_t k[3],
                                                      uint32_t scalar_u8q9) noexcept {
  c[0] += (k[0] * scalar_u8q9) >> 5;
  c[1] += (k[1] * scalar_u8q9) >> 5;
  c[2] += (k[2] * scalar_u8q9) >> 5;
}
__attribute__((always_inline)) inline void add_diffuse8(uint32_t c[3], const FastLight& l,
                                                        int32_t cos_nl_q30) noexcept {
  add_terms8(c, l.kd, cos8_q9(cos_nl_q30));
}
__attribute__((always_inline)) inline void add_specular8(uint32_t c[3], const FastLight& l,
                                                         uint32_t spec_q16) noexcept {
  add_terms8(c, l.ks, spec8_q9(spec_q16));
}
// The 8 bits of accumulated U8.16 channels (+ 0.5 already in the base), in place: clamped to
// 255, with one test for the three (a channel reaches 2^24 only in bright highlights).
__attribute__((always_inline)) inline void finish8(uint32_t c[3]) noexcept {
  if (((c[0] | c[1] | c[2]) >> 24) != 0) {
    for (int i = 0; i < 3; ++i) c[i] = c[i] > 0xFFFFFFu ? 0xFFFFFFu : c[i];
  }
  c[0] >>= 16;
  c[1] >>= 16;
  c[2] >>= 16;
}

// The whole fast path for a unit normal (Gouraud vertices, tests).
Rgb15 shade_fast(const FastShading& s, Vec3<Q2_30> n) noexcept;

}  // namespace fixel
