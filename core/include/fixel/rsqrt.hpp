// fixel/rsqrt.hpp: reciprocal square root, reciprocal and vector normalisation.
//
// Owns: the core's one rsqrt table (193 knots, kRsqrtKnots), the Newton iterations,
// ScaleFactor (a mantissa/exponent pair: value = mant * 2^-(30 + exp)), rsqrt_q / recip_q of
// any unsigned fixed-point input, mul_scale (value times a ScaleFactor into any output
// format), cos_q30 (dot / sqrt(len2)), normalize, normalize_wide (an exact int64 vector's
// direction: face and vertex normals), and rsqrt_mant_q29, the Phong span loop's
// per-pixel rsqrt (one Newton step from a linear seed).
//
// rsqrt_mant's method: x is normalised by an even shift to u in [1/4, 1) (Q0.32); a Q1.15
// seed indexed by the top 7 bits of u (interval width 1/128, the rsqrt at its midpoint: every
// second knot; relative seed error <= 7.8e-3) is refined by two Newton steps
// y <- y (3 - u y^2) / 2 in Q2.30: error 7.8e-3 -> 1.5 e^2 = 9.2e-5 -> 1.3e-8, plus rounding
// (~3 ulp of Q2.30 = 2.8e-9). Bound: relative error <= 2e-8 for every input
// (tests/unit/rsqrt.cpp and accuracy measure it; required: 1e-6). recip_q = rsqrt_q squared:
// relative error <= 5e-8.
//
// Cost: 6 exact 32x32->64 products (on Cortex-M0 each is 4 MULS via umul32_wide_portable,
// no __aeabi_lmul), one CLZ (target.hpp), one table load; cos_q30 adds one product and a
// 64-bit shift done on 32-bit halves. No division anywhere.
// rsqrt of 0 returns mant = 0: every product with it is 0 (normalize of a zero vector is zero).
#pragma once

#include "fixel/vec.hpp"

namespace fixel {

// value = mant * 2^-(30 + exp). mant is in [2^29, 2^31] for results of rsqrt_q/recip_q.
struct ScaleFactor {
  uint32_t mant;
  int32_t exp;
};

namespace detail {

constexpr uint64_t isqrt64(uint64_t v) noexcept {
  uint64_t r = 0, bit = uint64_t{1} << 62;
  while (bit > v) bit >>= 2;
  while (bit != 0) {
    if (v >= r + bit) {
      v -= r + bit;
      r = (r >> 1) + bit;
    } else {
      r >>= 1;
    }
    bit >>= 2;
  }
  return r;
}

// The one rsqrt table of the core, 193 knots at u = j / 256 for j = 64 .. 256 (Q1.15):
// round(2^15 sqrt(256 / (j + 64))) = round(sqrt(2^38 / (j + 64))), from the square root of
// four times that, truncated, then halved with rounding; the first, 2.0, stored as 65535.
// rsqrt_mant's seed for u in [(i + 32)/128, (i + 33)/128) is the knot at that interval's
// midpoint (2i + 65)/256, j = 2i + 1; rsqrt_mant_q29 interpolates between neighbours.
struct RsqrtKnots {
  uint16_t v[193];
};
constexpr RsqrtKnots make_rsqrt_knots() noexcept {
  RsqrtKnots t{};
  for (uint32_t j = 0; j < 193; ++j) {
    const uint64_t r = isqrt64((uint64_t{1} << 40) / (j + 64));
    const uint64_t k = (r + 1) / 2;
    t.v[j] = static_cast<uint16_t>(k > 65535 ? 65535 : k);
  }
  return t;
}
inline constexpr RsqrtKnots kRsqrtKnots = make_rsqrt_knots();

// round(a * b / 2^s) for unsigned 32-bit a, b, s in [1, 63].
constexpr uint64_t umul_shift_round(uint32_t a, uint32_t b, int s) noexcept {
  return static_cast<uint64_t>(shift_right_round64(static_cast<int64_t>(umul32_wide(a, b) >> 1), s - 1));
}

}  // namespace detail

// 2^30 / sqrt(u / 2^32) for u in [2^30, 2^32): a Q2.30 value in [2^30, 2^31].
constexpr uint32_t rsqrt_mant(uint32_t u) noexcept {
  uint32_t y = static_cast<uint32_t>(detail::kRsqrtKnots.v[2 * ((u >> 25) - 32) + 1]) << 15;
  for (int step = 0; step < 2; ++step) {
    // t = u y (Q0.32 * Q2.30 -> Q2.30, about sqrt(u) <= 1), w = t y (about 1.0 in Q2.30).
    const uint32_t t = static_cast<uint32_t>(detail::umul_shift_round(u, y, 32));
    const uint32_t w = static_cast<uint32_t>(detail::umul_shift_round(t, y, 30));
    const uint32_t z = (3u << 30) - w;                                      // 3 - u y^2
    y = static_cast<uint32_t>(detail::umul_shift_round(y, z, 31));          // y z / 2
  }
  return y > (1u << 31) ? (1u << 31) : y;
}

// round(a b / 2^S) modulo 2^32 (S in [17, 32]) for unsigned 32-bit a, b: the Phong span's
// products (rsqrt_mant_q29, its cosines). Where there is no long multiply (Cortex-M0) from
// the four 16x16 products without a 64-bit carry chain: with M1 = ah bl, M2 = al bh,
// L = al bl, a b = H 2^32 + S' 2^16 + (L mod 2^16) for H = ah bh + M1 / 2^16 + M2 / 2^16 and
// S' = M1 mod 2^16 + M2 mod 2^16 + L / 2^16 < 3 2^16, and since the low 16 bits cannot carry
// past 2^(S-1) + 2^16 k, round(a b / 2^S) = H 2^(32-S) + (S' + 2^(S-17)) / 2^(S-16). The same
// integer as the 64-bit expression (tests/unit/rsqrt.cpp compares the two).
template <int S>
__attribute__((always_inline)) constexpr uint32_t umul_round_shr_portable(uint32_t a, uint32_t b) noexcept {
  static_assert(S >= 17 && S <= 32, "S in [17, 32]");
  const uint32_t ah = a >> 16, al = a & 0xFFFFu, bh = b >> 16, bl = b & 0xFFFFu;
  const uint32_t m1 = ah * bl, m2 = al * bh, l = al * bl;
  const uint32_t h = ah * bh + (m1 >> 16) + (m2 >> 16);
  const uint32_t sl = (m1 & 0xFFFFu) + (m2 & 0xFFFFu) + (l >> 16);
  const uint32_t lo = (sl + (1u << (S - 17))) >> (S - 16);
  if constexpr (S == 32) {
    return h + lo;
  } else {
    return (h << (32 - S)) + lo;
  }
}
template <int S>
__attribute__((always_inline)) constexpr uint32_t umul_round_shr(uint32_t a, uint32_t b) noexcept {
  if (kNoLongMultiply) return umul_round_shr_portable<S>(a, b);
  return static_cast<uint32_t>((static_cast<uint64_t>(a) * b + (uint64_t{1} << (S - 1))) >> S);
}
// The same for a signed a and b >= 0 (the result is the signed product's, modulo 2^32): a < 0
// is a + 2^32 unsigned, which adds b 2^32 to the product, b 2^(32-S) to the result. (b as
// int32, so that the native product is one 32x32->64 signed multiply.)
template <int S>
__attribute__((always_inline)) constexpr int32_t smul_round_shr(int32_t a, int32_t b) noexcept {
  if (kNoLongMultiply) {
    const uint32_t ub = static_cast<uint32_t>(b);
    const uint32_t r = umul_round_shr_portable<S>(static_cast<uint32_t>(a), ub);
    return static_cast<int32_t>(a < 0 ? r - (ub << (32 - S)) : r);
  }
  return static_cast<int32_t>((static_cast<int64_t>(a) * b + (int64_t{1} << (S - 1))) >> S);
}

// 2^29 / sqrt(u / 2^32) for u in [2^30, 2^32): Q1.29 in [2^29, 2^30], so that it multiplies
// signed values without a clamp (the Phong span loop's per-pixel rsqrt). Seed (Q2.30): linear
// between the knots, within 2.3e-5 of the rsqrt (h^2 / 8 max |f'' / f| = 2^-19 * 12 at
// u = 1/4, plus the knot rounding); then one Newton step y <- y (3 - u y^2) / 2 (error
// -1.5 e^2 = 8e-10) with the products rounded. Measured over every u: relative error in
// [-1.9e-9, 1.4e-9] (tests/unit/raster_span.cpp checks random inputs against 2.5e-9).
// Four multiplies (one 32-bit, three 32x32->64: umul_round_shr).
// Forced inline on 64-bit hosts and on Cortex-M0: measured on S1 Phong, x86-64 -2.9
// instructions a pixel, Cortex-M0 -Os -9.5 (since its products are umul_round_shr's; +8.7
// with the 64-bit products before), but Cortex-M3 +0.6.
#if FIXEL_64BIT || FIXEL_ARM_BASELINE
#define FIXEL_RSQRT_SPAN_INLINE __attribute__((always_inline))
#else
#define FIXEL_RSQRT_SPAN_INLINE
#endif
FIXEL_RSQRT_SPAN_INLINE inline uint32_t rsqrt_mant_q29(uint32_t u) noexcept {
  const uint32_t j = (u >> 24) - 64, f = (u >> 8) & 0xFFFFu;
  const uint32_t a = detail::kRsqrtKnots.v[j], b = detail::kRsqrtKnots.v[j + 1];
  const uint32_t y = (a << 15) - (((a - b) * f) >> 1);  // a - b <= 2^9: the product < 2^25
  const uint32_t t = umul_round_shr<32>(u, y);
  const uint32_t w = umul_round_shr<30>(t, y);
  const uint32_t z = (3u << 30) - w;  // 3 - u y^2, Q2.30
  return umul_round_shr<32>(y, z);  // y z / 2
}

// 1/sqrt(x) for x = x_raw * 2^-frac (frac in [0, 62], x_raw < 2^63).
constexpr ScaleFactor rsqrt_q(uint64_t x_raw, int frac) noexcept {
  if (x_raw == 0) return {0, 0};
  if (frac & 1) {  // make the fraction even so that its square root is an integer shift
    if (x_raw >> 62) {
      x_raw >>= 1;
      frac -= 1;
    } else {
      x_raw <<= 1;
      frac += 1;
    }
  }
  const int k = clz64(x_raw) & ~1;            // even shift: w in [2^62, 2^64)
  const uint64_t w = shl64(x_raw, k);
  const uint32_t u = static_cast<uint32_t>(w >> 32);  // truncation: relative error < 2^-30
  // x = u * 2^(32 - k - frac); 1/sqrt(u * 2^-32) = mant * 2^-30.
  return {rsqrt_mant(u), 32 - k / 2 - frac / 2};
}

// 1/x for x = x_raw * 2^-frac: rsqrt squared (relative error <= 5e-8). x = 0 gives mant 0.
constexpr ScaleFactor recip_q(uint64_t x_raw, int frac) noexcept {
  const ScaleFactor r = rsqrt_q(x_raw, frac);
  // (m 2^-(30+e))^2 = round(m^2 / 2^31) * 2^-(30 + 2e - 1); m^2 <= 2^62 keeps it below 2^31+1.
  const uint64_t m = detail::umul_shift_round(r.mant, r.mant, 31);
  return {static_cast<uint32_t>(m), 2 * r.exp - 1};
}

// round(v * s) in a format with out_frac fraction bits, where v = v_raw * 2^-v_frac; saturated.
constexpr int32_t mul_scale(int32_t v_raw, int v_frac, ScaleFactor s, int out_frac) noexcept {
  const bool neg = v_raw < 0;
  const uint32_t mag = neg ? 0u - static_cast<uint32_t>(v_raw) : static_cast<uint32_t>(v_raw);
  const uint64_t p = umul32_wide(mag, s.mant);  // < 2^63
  const int sh = v_frac + 30 + s.exp - out_frac;
  int64_t r = 0;
  if (sh >= 63) {
    r = 0;
  } else if (sh >= 0) {
    r = shift_right_round64(static_cast<int64_t>(p), sh);
  } else {
    r = shift_left_sat64(static_cast<int64_t>(p), sh < -62 ? 62 : -sh);
  }
  return saturate<int32_t>(neg ? -r : r);
}

// dot / sqrt(len2) in Q2.30: the cosine from an unnormalised normal's dot product and squared
// length (both exact or forward-differenced), dot = dot_raw * 2^-dot_frac,
// len2 = len2_raw * 2^-len2_frac. For the specular lookup to reach 0.5/255 at n = 2000 the
// cosine must be right to ~1e-6, so dot and len2 need >= 21 significant bits.
constexpr int32_t cos_q30(int32_t dot_raw, int dot_frac, uint32_t len2_raw, int len2_frac) noexcept {
  return mul_scale(dot_raw, dot_frac, rsqrt_q(len2_raw, len2_frac), 30);
}
constexpr int32_t cos_q30(int64_t dot_raw, int dot_frac, uint64_t len2_raw, int len2_frac) noexcept {
  // Bring a 64-bit dot into 32 bits first (keeps >= 30 significant bits).
  const uint64_t mag = static_cast<uint64_t>(dot_raw < 0 ? -dot_raw : dot_raw);
  const int bits = 64 - clz64(mag);
  const int sh = bits > 31 ? bits - 31 : 0;
  const int64_t d = dot_raw < 0 ? -static_cast<int64_t>(shr64(mag, sh)) : static_cast<int64_t>(shr64(mag, sh));
  return mul_scale(static_cast<int32_t>(d), dot_frac - sh, rsqrt_q(len2_raw, len2_frac), 30);
}

// v / |v| as a Q2.30 unit vector; the zero vector stays zero.
template <typename T>
constexpr Vec3<Q2_30> normalize(Vec3<T> v) noexcept {
  static_assert(sizeof(typename T::storage_type) == 4 || sizeof(typename T::storage_type) == 2,
                "16- or 32-bit components");
  const int64_t l2 = dot_wide(v, v);
  const ScaleFactor r = rsqrt_q(static_cast<uint64_t>(l2 < 0 ? 0 : l2), 2 * T::frac_bits);
  auto c = [&](T a) {
    return Q2_30::from_raw(mul_scale(static_cast<int32_t>(a.raw), T::frac_bits, r, 30));
  };
  return {c(v.x), c(v.y), c(v.z)};
}

// The direction of an exact wide vector (|v_k| < 2^63, big = the largest |v_k|) as a Q2.30
// unit vector: the components shifted right together until each fits 30 bits, then
// normalised; the zero vector stays zero. The shift is searched, not taken from clz64: the
// vectors here nearly always need none or one step (S1's face and vertex normals, the 36k
// sphere's), where the search is one or two compares and clz64 measured more instructions.
constexpr Vec3<Q2_30> normalize_wide(const int64_t v[3], int64_t big) noexcept {
  int sh = 0;
  while ((big >> sh) >= (int64_t{1} << 30)) ++sh;
  using Raw = Fixed<int32_t, 30>;
  return normalize(Vec3<Raw>{Raw::from_raw(static_cast<int32_t>(v[0] >> sh)),
                             Raw::from_raw(static_cast<int32_t>(v[1] >> sh)),
                             Raw::from_raw(static_cast<int32_t>(v[2] >> sh))});
}

// |v| in format R (len2 * rsqrt(len2)).
template <typename R, typename T>
constexpr R length(Vec3<T> v) noexcept {
  const int64_t l2 = dot_wide(v, v);
  if (l2 <= 0) return R::zero();
  const ScaleFactor r = rsqrt_q(static_cast<uint64_t>(l2), 2 * T::frac_bits);
  // len = l2 * rsqrt(l2); l2 may exceed 32 bits: drop low bits first (>= 30 significant kept).
  const int bits = 64 - clz64(static_cast<uint64_t>(l2));
  const int sh = bits > 31 ? bits - 31 : 0;
  const int64_t a = static_cast<int64_t>(shr64(static_cast<uint64_t>(l2), sh));
  using RS = typename R::storage_type;
  return R{saturate<RS>(mul_scale(static_cast<int32_t>(a), 2 * T::frac_bits - sh, r, R::frac_bits))};
}

}  // namespace fixel
