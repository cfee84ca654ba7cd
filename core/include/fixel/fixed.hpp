// fixel/fixed.hpp: Q-format fixed-point numbers and the exact integer helpers under them.
//
// Owns: Fixed<Storage, FracBits> (the value is raw * 2^-FracBits), the named formats (Q16_16,
// Q2_30, ...), saturation, rounding multiply/divide, and 32x32->64 products that never call
// __aeabi_lmul on Cortex-M0 (16x16->32 partial products there, one UMULL/SMULL elsewhere; the
// result is exact either way, so host and MCU agree bit for bit).
//
// Rounding and overflow, everywhere in this header:
//  - "round" means round half up: floor(x + 1/2), done as (v + 2^(s-1)) >> s with an arithmetic
//    shift (GCC and Clang define >> of a negative value as arithmetic).
//  - Every conversion, add, subtract, multiply and divide saturates to the storage range of the
//    result type instead of wrapping. Division by zero gives the maximum (or minimum, for a
//    negative dividend) and 0/0 gives 0.
// Freestanding: no float, no libm, no heap. Safe to include from core/ and from host code.
#pragma once

#include <limits>
#include <stdint.h>
#include <type_traits>

#include "fixel/recip.hpp"  // udiv32_by16: udiv64_32_portable's digits
#include "fixel/target.hpp"

namespace fixel {

// ---- bits and magnitudes -------------------------------------------------------------------

// Bits needed for v (0 for 0), and |v| as unsigned (also for INT64_MIN).
constexpr int bit_length64(uint64_t v) noexcept { return 64 - clz64(v); }
constexpr uint64_t magnitude64(int64_t v) noexcept {
  return v < 0 ? 0u - static_cast<uint64_t>(v) : static_cast<uint64_t>(v);
}

// ---- exact wide products ------------------------------------------------------------------

// Cortex-M0/M0+ and ARMv8-M baseline multiply 32x32->32 only (target.hpp): there the wide
// products below are built from 16-bit halves.
inline constexpr bool kNoLongMultiply = FIXEL_ARM_BASELINE != 0;

// a * b exactly, with four 16x16->32 multiplies: what Cortex-M0 (MULS is 32x32->32) can do
// without a library call. Always available so that tests can compare it with the native product.
__attribute__((always_inline)) constexpr uint64_t umul32_wide_portable(uint32_t a, uint32_t b) noexcept {
  const uint32_t al = a & 0xFFFFu, ah = a >> 16, bl = b & 0xFFFFu, bh = b >> 16;
  const uint32_t ll = al * bl, lh = al * bh, hl = ah * bl, hh = ah * bh;
  const uint32_t mid = lh + (ll >> 16);             // <= (2^16-1)^2 + 2^16-1: no overflow
  const uint32_t mid2 = (mid & 0xFFFFu) + hl;       // likewise
  const uint32_t lo = (mid2 << 16) | (ll & 0xFFFFu);
  const uint32_t hi = hh + (mid >> 16) + (mid2 >> 16);
  return (static_cast<uint64_t>(hi) << 32) | lo;
}

constexpr uint64_t umul32_wide(uint32_t a, uint32_t b) noexcept {
  return kNoLongMultiply ? umul32_wide_portable(a, b) : static_cast<uint64_t>(a) * b;
}

// Signed a * b exactly from the unsigned product with a two's complement correction: the
// Cortex-M0 form, always available so that tests/unit/fixed.cpp can check it on the host.
constexpr int64_t smul32_wide_portable(int32_t a, int32_t b) noexcept {
  const uint32_t ua = static_cast<uint32_t>(a), ub = static_cast<uint32_t>(b);
  uint64_t p = umul32_wide_portable(ua, ub);
  if (a < 0) p -= static_cast<uint64_t>(ub) << 32;
  if (b < 0) p -= static_cast<uint64_t>(ua) << 32;
  return static_cast<int64_t>(p);
}

// The halves of a: a = high16(a) 2^16 + low16(a), 0 <= low16(a) < 2^16 (arithmetic shift).
constexpr int32_t high16(int32_t a) noexcept { return a >> 16; }
constexpr int32_t low16(int32_t a) noexcept { return static_cast<int32_t>(static_cast<uint32_t>(a) & 0xFFFFu); }

// a * b exactly for a 16-bit b (Q4.12 positions, Q1.15 normals): two 32-bit multiplies of
// the halves of a (|hi b| <= 2^30, |lo b| < 2^31) on Cortex-M0, the native product elsewhere.
constexpr int64_t smul32x16_wide_portable(int32_t a, int16_t b) noexcept {
  return int64_t{high16(a) * b} * 65536 + int64_t{low16(a) * b};
}
constexpr int64_t smul32x16_wide(int32_t a, int16_t b) noexcept {
  return kNoLongMultiply ? smul32x16_wide_portable(a, b) : static_cast<int64_t>(a) * b;
}

// a0 b0 + a1 b1 + a2 b2 exactly (the rows of the vertex transforms). On Cortex-M0 the high
// and the low 16-bit halves' products are summed apart and combined once: six MULS and one
// 64-bit shift instead of three 64-bit combines. |hi b| <= 2^30 and |lo b| < 2^31.
constexpr int64_t dot3_32x16_wide_portable(int32_t a0, int32_t a1, int32_t a2, int16_t b0, int16_t b1,
                                           int16_t b2) noexcept {
  const int64_t hi_sum = int64_t{high16(a0) * b0} + int64_t{high16(a1) * b1} + int64_t{high16(a2) * b2};
  const int64_t lo_sum = int64_t{low16(a0) * b0} + int64_t{low16(a1) * b1} + int64_t{low16(a2) * b2};
  return hi_sum * 65536 + lo_sum;
}
constexpr int64_t dot3_32x16_wide(int32_t a0, int32_t a1, int32_t a2, int16_t b0, int16_t b1, int16_t b2) noexcept {
  return kNoLongMultiply ? dot3_32x16_wide_portable(a0, a1, a2, b0, b1, b2)
                         : int64_t{a0} * b0 + int64_t{a1} * b1 + int64_t{a2} * b2;
}

constexpr int64_t smul32_wide(int32_t a, int32_t b) noexcept {
  return kNoLongMultiply ? smul32_wide_portable(a, b) : static_cast<int64_t>(a) * b;  // one SMULL / IMUL
}

// a * b exactly, cheapest when |b| < 2^15 (small screen deltas and edge terms, the common
// case): there two 32-bit multiplies on Cortex-M0 instead of four.
constexpr int64_t smul32_wide_small_portable(int32_t a, int32_t b) noexcept {
  return b >= INT16_MIN && b <= INT16_MAX ? smul32x16_wide_portable(a, static_cast<int16_t>(b))
                                          : smul32_wide_portable(a, b);
}
constexpr int64_t smul32_wide_small(int32_t a, int32_t b) noexcept {
  return kNoLongMultiply ? smul32_wide_small_portable(a, b) : static_cast<int64_t>(a) * b;
}

// 16x16->32: one MULS on every ARM core.
constexpr int32_t mul16x16(int16_t a, int16_t b) noexcept {
  return static_cast<int32_t>(a) * static_cast<int32_t>(b);
}
constexpr uint32_t umul16x16(uint16_t a, uint16_t b) noexcept {
  return static_cast<uint32_t>(a) * static_cast<uint32_t>(b);
}

// ---- 64-bit shifts by a variable amount, on 32-bit halves ------------------------------------
// Cortex-M0 would call __aeabi_llsl/__aeabi_llsr for `v << s` with a run-time s; these do the
// same with 32-bit shifts only. s in [0, 63].
constexpr uint64_t shl64(uint64_t v, int s) noexcept {
  const uint32_t hi = static_cast<uint32_t>(v >> 32), lo = static_cast<uint32_t>(v);
  if (s == 0) return v;
  if (s < 32) {
    return (static_cast<uint64_t>((hi << s) | (lo >> (32 - s))) << 32) | (lo << s);
  }
  return static_cast<uint64_t>(lo << (s - 32)) << 32;
}
constexpr uint64_t shr64(uint64_t v, int s) noexcept {
  const uint32_t hi = static_cast<uint32_t>(v >> 32), lo = static_cast<uint32_t>(v);
  if (s == 0) return v;
  if (s < 32) {
    return (static_cast<uint64_t>(hi >> s) << 32) | ((lo >> s) | (hi << (32 - s)));
  }
  return hi >> (s - 32);
}

// The low 32 bits of v >> s for s in [1, 31]: on 32-bit targets from the halves, where a 64-bit
// shift by a variable is a library call (Cortex-M0) or a branchy sequence; the same value.
__attribute__((always_inline)) constexpr uint32_t low32_shr(uint64_t v, int s) noexcept {
#if FIXEL_64BIT
  return static_cast<uint32_t>(v >> s);
#else
  return (static_cast<uint32_t>(v) >> s) | (static_cast<uint32_t>(v >> 32) << (32 - s));
#endif
}

// ---- saturation and rounding shifts ---------------------------------------------------------

template <typename S>
constexpr S saturate(int64_t v) noexcept {
  static_assert(std::is_integral<S>::value && sizeof(S) <= 4, "storage up to 32 bits");
  constexpr int64_t lo = static_cast<int64_t>(std::numeric_limits<S>::min());
  constexpr int64_t hi = static_cast<int64_t>(std::numeric_limits<S>::max());
  return static_cast<S>(v < lo ? lo : (v > hi ? hi : v));
}

// v * 2^-s rounded half up, s in [0, 62]. Variable s is done on 32-bit halves, so Cortex-M0 does
// not call __aeabi_lasr; the result is identical to the plain 64-bit expression.
constexpr int64_t shift_right_round64(int64_t v, int s) noexcept {
  if (s <= 0) return v;
#if !FIXEL_ARM_BASELINE
  {  // cores with 64-bit shifts in hardware or inline: the same result, directly
    const uint64_t w = static_cast<uint64_t>(v) + (uint64_t{1} << (s - 1));
    const bool over = v >= 0 && static_cast<int64_t>(w) < 0;
    return over ? static_cast<int64_t>(w >> s) : (static_cast<int64_t>(w) >> s);
  }
#endif
  // v + 2^(s-1) in unsigned arithmetic; it passes INT64_MAX only for large positive v, and then
  // the shift must be logical instead of arithmetic.
  const uint64_t uv = static_cast<uint64_t>(v) + shl64(1, s - 1);
  const bool wrapped = v >= 0 && (uv >> 63) != 0;
  const uint32_t hi = static_cast<uint32_t>(uv >> 32), lo = static_cast<uint32_t>(uv);
  const uint32_t sign = (!wrapped && (hi >> 31) != 0) ? 0xFFFFFFFFu : 0u;
  uint32_t rhi = 0, rlo = 0;
  if (s < 32) {
    rlo = (lo >> s) | (hi << (32 - s));
    rhi = (hi >> s) | (s > 0 ? (sign << (32 - s)) : 0u);
  } else {
    const int t = s - 32;
    rlo = t == 0 ? hi : ((hi >> t) | (sign << (32 - t)));
    rhi = sign;
  }
  return static_cast<int64_t>((static_cast<uint64_t>(rhi) << 32) | rlo);
}

// v * 2^-s rounded half up and saturated to int32.
constexpr int32_t shift_round_sat32(int64_t v, int s) noexcept {
  return saturate<int32_t>(shift_right_round64(v, s));
}

// The same with a compile-time shift, for |v| < 2^62 (any exact 32x32 product or a sum of
// three of them at most 2^61 each): the bias add cannot overflow, so it is two instructions on
// 64-bit cores and a constant-shift sequence on Cortex-M0.
template <int S>
constexpr int32_t round_shift_sat32(int64_t v) noexcept {
  static_assert(S > 0 && S < 63, "shift in [1, 62]");
  constexpr int64_t bias = int64_t{1} << (S - 1);
  // Out-of-contract input (an already saturated INT64_MAX, found by fuzz.raster) saturates
  // instead of overflowing the bias add.
  if (v > INT64_MAX - bias) return INT32_MAX;
  return saturate<int32_t>((v + bias) >> S);
}
// round(a * b / 2^S) saturated to int32 (round half up).
template <int S>
constexpr int32_t mul_round_sat32(int32_t a, int32_t b) noexcept {
  return round_shift_sat32<S>(smul32_wide(a, b));
}

// v * 2^s saturated to int64 (s in [0, 62]).
constexpr int64_t shift_left_sat64(int64_t v, int s) noexcept {
  if (s <= 0) return v;
  const int64_t lim = static_cast<int64_t>(shr64(static_cast<uint64_t>(INT64_MAX), s));
  if (v > lim) return std::numeric_limits<int64_t>::max();
  if (v < -lim - 1) return std::numeric_limits<int64_t>::min();
  return static_cast<int64_t>(shl64(static_cast<uint64_t>(v), s));
}

// Round-to-nearest division (ties away from zero); den == 0 saturates by the sign of num.
constexpr int64_t div_round64(int64_t num, int64_t den) noexcept {
  if (den == 0) {
    return num > 0 ? std::numeric_limits<int64_t>::max()
                   : (num < 0 ? std::numeric_limits<int64_t>::min() : 0);
  }
  if (den < 0) {
    num = -num;  // callers keep |num| < 2^62
    den = -den;
  }
  const int64_t half = den / 2;
  return num >= 0 ? (num + half) / den : -((-num + half) / den);
}

// 64-bit targets divide 64-bit integers in one instruction; 32-bit ones call a library
// routine. The helpers below pick the cheaper exact method per target: the results are the
// same integers either way, so images stay bit-identical between host and MCU.
#define FIXEL_NATIVE_DIV64 FIXEL_64BIT

// n / d for a 64-bit n and a 32-bit d != 0 whose quotient fits 32 bits ((n >> 32) < d),
// exactly (the remainder too, if asked), with 32-bit divisions and products only: Knuth's
// algorithm D on two 16-bit digits. Cortex-M has no 64-bit divide (a 64/64 library call
// costs ~100-200 instructions; this is two UDIVs on M3). tests/unit/fixed.cpp checks it.
constexpr uint32_t udiv64_32_portable(uint64_t n, uint32_t d, uint32_t* rem = nullptr) noexcept {
  const uint32_t u1 = static_cast<uint32_t>(n >> 32), u0 = static_cast<uint32_t>(n);
  const int s = clz32_nonzero(d);  // d != 0
  const uint32_t v = d << s;
  const uint32_t vn1 = v >> 16, vn0 = v & 0xFFFFu;
  const uint32_t un32 = s == 0 ? u1 : (u1 << s) | (u0 >> (32 - s));
  const uint32_t un10 = u0 << s;
  const uint32_t un1 = un10 >> 16, un0 = un10 & 0xFFFFu;
  // Each quotient digit divides by vn1 in [2^15, 2^16) (udiv32_by16: by the exact reciprocal
  // where there is no divide instruction).
  uint32_t rhat = 0;
  uint32_t q1 = udiv32_by16(un32, vn1, &rhat);
  while (q1 > 0xFFFFu || q1 * vn0 > ((rhat << 16) | un1)) {
    --q1;
    rhat += vn1;
    if (rhat > 0xFFFFu) break;
  }
  const uint32_t un21 = (un32 << 16) + un1 - q1 * v;  // modulo 2^32, as the algorithm needs
  uint32_t q0 = udiv32_by16(un21, vn1, &rhat);
  while (q0 > 0xFFFFu || q0 * vn0 > ((rhat << 16) | un0)) {
    --q0;
    rhat += vn1;
    if (rhat > 0xFFFFu) break;
  }
  if (rem != nullptr) *rem = ((un21 << 16) + un0 - q0 * v) >> s;
  return (q1 << 16) | q0;
}

// udiv64_32_portable on 32-bit targets, the native division on 64-bit ones (same result).
constexpr uint32_t udiv64_32(uint64_t n, uint32_t d, uint32_t* rem = nullptr) noexcept {
#if FIXEL_NATIVE_DIV64
  if (rem != nullptr) *rem = static_cast<uint32_t>(n % d);
  return static_cast<uint32_t>(n / d);
#else
  return udiv64_32_portable(n, d, rem);
#endif
}

// n / d for any 64-bit n and 0 < d < 2^32 (the remainder too, if asked): a 32-bit division of
// the high word, then udiv64_32_portable for the rest, whose quotient fits 32 bits. No 64-bit
// library division (__aeabi_uldivmod / __divdi3, ~500 bytes on Cortex-M0); exact.
constexpr uint64_t udiv64_by32_portable(uint64_t n, uint32_t d, uint32_t* rem = nullptr) noexcept {
  const uint32_t hi = static_cast<uint32_t>(n >> 32);
  if (hi < d) return udiv64_32_portable(n, d, rem);
  const uint32_t qh = hi / d;
  const uint64_t rest = (uint64_t{hi - qh * d} << 32) | static_cast<uint32_t>(n);
  return (uint64_t{qh} << 32) | udiv64_32_portable(rest, d, rem);
}

// The signed quotient of a magnitude q: -q when negative (modulo 2^64, so 2^63 is INT64_MIN).
constexpr int64_t signed_quotient(uint64_t q, bool negative) noexcept {
  return static_cast<int64_t>(negative ? 0u - q : q);
}

// n / d truncated toward zero (C++'s /) for a 32-bit d != 0: the native division on 64-bit
// targets, udiv64_by32_portable on 32-bit ones (the same result).
constexpr int64_t sdiv64_by32(int64_t n, int32_t d) noexcept {
#if FIXEL_NATIVE_DIV64
  return n / d;
#else
  const uint32_t dm = d < 0 ? 0u - static_cast<uint32_t>(d) : static_cast<uint32_t>(d);
  return signed_quotient(udiv64_by32_portable(magnitude64(n), dm), (n < 0) != (d < 0));
#endif
}

// floor(n / d) (raster_triangle.hpp's floor_div) for 0 < d < 2^32, likewise.
constexpr int64_t floor_div_by32(int64_t n, uint32_t d) noexcept {
#if FIXEL_NATIVE_DIV64
  return n >= 0 ? n / d : -((-n + d - 1) / d);
#else
  uint32_t r = 0;
  const uint64_t q = udiv64_by32_portable(magnitude64(n), d, &r);
  return n >= 0 ? static_cast<int64_t>(q) : signed_quotient(q + (r != 0 ? 1u : 0u), true);
#endif
}

// n / d for d != 0, without the 64-bit library division: udiv64_by32_portable for d < 2^32
// (every caller's usual case), else a restoring division, one quotient bit a step.
constexpr uint64_t udiv64_portable(uint64_t n, uint64_t d) noexcept {
  if ((d >> 32) == 0) return udiv64_by32_portable(n, static_cast<uint32_t>(d));
  uint64_t q = 0, r = 0;  // r < d <= 2^63 before each shift: no overflow
  for (int i = 63; i >= 0; --i) {
    r = (r << 1) | ((n >> i) & 1u);
    if (r >= d) {
      r -= d;
      q |= uint64_t{1} << i;
    }
  }
  return q;
}

// div_round64 through udiv64_portable: the same result for every num and den.
constexpr int64_t div_round64_portable(int64_t num, int64_t den) noexcept {
  if (den == 0) return div_round64(num, den);  // saturates by the sign; no division
  const uint64_t d = magnitude64(den);
  return signed_quotient(udiv64_portable(magnitude64(num) + d / 2, d), (num < 0) != (den < 0));
}

// div_round64, meant for 0 < den < 2^32: through udiv64_portable (always on 32-bit targets,
// whose core then links no 64-bit library division; on 64-bit ones when `portable`), else the
// native division. The same result either way, for every den.
constexpr int64_t div_round64_den32(int64_t num, int64_t den, bool portable = !FIXEL_NATIVE_DIV64) noexcept {
#if FIXEL_NATIVE_DIV64
  if (!portable) return div_round64(num, den);
#else
  (void)portable;
#endif
  return div_round64_portable(num, den);
}

// num / den truncated toward zero (C++'s /) for den != 0, meant for 0 < den < 2^32; likewise
// through udiv64_portable: the same result as num / den.
constexpr int64_t div64_den32(int64_t num, int64_t den, bool portable = !FIXEL_NATIVE_DIV64) noexcept {
#if FIXEL_NATIVE_DIV64
  if (!portable) return num / den;
#else
  (void)portable;
#endif
  if (den == 0) return 0;  // undefined for C++'s / as well; no caller divides by 0
  return signed_quotient(udiv64_portable(magnitude64(num), magnitude64(den)), (num < 0) != (den < 0));
}

// a * b for a 64-bit a and an unsigned 32-bit b whose product fits int64: one native
// product, or on cores without a long multiply (Cortex-M0) a 32x32->64 product of the low
// word and a 32-bit one of the high word, summed modulo 2^64 (the same value, no __aeabi_lmul).
constexpr int64_t smul64x32_portable(int64_t a, uint32_t b) noexcept {
  const uint64_t u = static_cast<uint64_t>(a);
  const uint64_t lo = umul32_wide_portable(static_cast<uint32_t>(u), b);
  const uint32_t hi = static_cast<uint32_t>(u >> 32) * b;
  return static_cast<int64_t>(lo + (static_cast<uint64_t>(hi) << 32));
}
constexpr int64_t smul64x32(int64_t a, uint32_t b) noexcept {
  return kNoLongMultiply ? smul64x32_portable(a, b) : a * static_cast<int64_t>(b);
}

// ---- the Q-format type -----------------------------------------------------------------------

template <typename S, int F>
struct Fixed {
  static_assert(std::is_integral<S>::value && sizeof(S) <= 4, "storage: an integer up to 32 bits");
  static_assert(F >= 0 && F < 32, "fraction bits in [0, 31]");
  using storage_type = S;
  static constexpr int frac_bits = F;
  static constexpr bool is_signed = std::is_signed<S>::value;

  S raw;  // value = raw * 2^-F

  static constexpr Fixed from_raw(S r) noexcept { return Fixed{r}; }
  static constexpr Fixed from_raw_sat(int64_t r) noexcept { return Fixed{saturate<S>(r)}; }
  // Integer to fixed, saturating.
  static constexpr Fixed from_int(int32_t v) noexcept {
    return Fixed{saturate<S>(shift_left_sat64(v, F))};
  }
  // num/den rounded to the nearest representable value, saturating (a compile-time constant
  // helper: Fixed::ratio(3, 4) is 0.75).
  static constexpr Fixed ratio(int64_t num, int64_t den) noexcept {
    return Fixed{saturate<S>(div_round64(shift_left_sat64(num, F), den))};
  }
  static constexpr Fixed one() noexcept { return from_int(1); }  // saturates if 1 is out of range
  static constexpr Fixed zero() noexcept { return Fixed{0}; }
  static constexpr Fixed max() noexcept { return Fixed{std::numeric_limits<S>::max()}; }
  static constexpr Fixed min() noexcept { return Fixed{std::numeric_limits<S>::min()}; }
  static constexpr Fixed epsilon() noexcept { return Fixed{1}; }

  constexpr int64_t wide() const noexcept { return static_cast<int64_t>(raw); }
  // Integer part, rounded toward -infinity.
  constexpr int32_t to_int_floor() const noexcept {
    return static_cast<int32_t>(wide() >> F);
  }
  // Nearest integer, half up.
  constexpr int32_t to_int_round() const noexcept { return shift_round_sat32(wide(), F); }

  // Conversion to another format: rounded half up when fraction bits are dropped, saturated.
  template <typename To>
  constexpr To to() const noexcept {
    constexpr int d = To::frac_bits - F;
    using TS = typename To::storage_type;
    if constexpr (d >= 0) {
      return To{saturate<TS>(shift_left_sat64(wide(), d))};
    } else {
      return To{saturate<TS>(shift_right_round64(wide(), -d))};
    }
  }

  constexpr Fixed operator-() const noexcept { return from_raw_sat(-wide()); }
  friend constexpr Fixed operator+(Fixed a, Fixed b) noexcept {
    return from_raw_sat(a.wide() + b.wide());
  }
  friend constexpr Fixed operator-(Fixed a, Fixed b) noexcept {
    return from_raw_sat(a.wide() - b.wide());
  }
  // Same-format product: exact product, rounded half up to F bits, saturated.
  friend constexpr Fixed operator*(Fixed a, Fixed b) noexcept {
    return from_raw_sat(shift_right_round64(wide_product(a.raw, b.raw), F));
  }
  // Same-format quotient: rounded to nearest (ties away from zero), saturated; x/0 saturates.
  friend constexpr Fixed operator/(Fixed a, Fixed b) noexcept {
    return from_raw_sat(div_round64(shift_left_sat64(a.wide(), F), b.wide()));
  }
  Fixed& operator+=(Fixed b) noexcept { return *this = *this + b; }
  Fixed& operator-=(Fixed b) noexcept { return *this = *this - b; }
  Fixed& operator*=(Fixed b) noexcept { return *this = *this * b; }

  friend constexpr bool operator==(Fixed a, Fixed b) noexcept { return a.raw == b.raw; }
  friend constexpr bool operator!=(Fixed a, Fixed b) noexcept { return a.raw != b.raw; }
  friend constexpr bool operator<(Fixed a, Fixed b) noexcept { return a.raw < b.raw; }
  friend constexpr bool operator<=(Fixed a, Fixed b) noexcept { return a.raw <= b.raw; }
  friend constexpr bool operator>(Fixed a, Fixed b) noexcept { return a.raw > b.raw; }
  friend constexpr bool operator>=(Fixed a, Fixed b) noexcept { return a.raw >= b.raw; }

  // Exact product of two raw values of any storage up to 32 bits (no __aeabi_lmul on M0).
  static constexpr int64_t wide_product(S a, S b) noexcept {
    if constexpr (sizeof(S) <= 2) {
      return static_cast<int64_t>(static_cast<int32_t>(a) * static_cast<int32_t>(b));
    } else if constexpr (std::is_signed<S>::value) {
      return smul32_wide(static_cast<int32_t>(a), static_cast<int32_t>(b));
    } else {
      const uint64_t p = umul32_wide(static_cast<uint32_t>(a), static_cast<uint32_t>(b));
      return p > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())
                 ? std::numeric_limits<int64_t>::max()
                 : static_cast<int64_t>(p);
    }
  }
};

// Mixed-format product: a * b rounded half up into format R, saturated.
template <typename R, typename SA, int FA, typename SB, int FB>
constexpr R mul(Fixed<SA, FA> a, Fixed<SB, FB> b) noexcept {
  int64_t p = 0;  // C++17 constexpr: no uninitialised locals
  if constexpr (sizeof(SA) <= 2 && sizeof(SB) <= 2) {
    p = static_cast<int64_t>(static_cast<int32_t>(a.raw) * static_cast<int32_t>(b.raw));
  } else if constexpr (std::is_unsigned<SA>::value && std::is_unsigned<SB>::value) {
    const uint64_t up = umul32_wide(static_cast<uint32_t>(a.raw), static_cast<uint32_t>(b.raw));
    p = up > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())
            ? std::numeric_limits<int64_t>::max()
            : static_cast<int64_t>(up);
  } else {
    // Any storage up to 32 bits, other than uint32 x uint32, fits int32 or is non-negative
    // below 2^32; a uint32 operand is split so that the product stays exact.
    if constexpr (std::is_same<SA, uint32_t>::value) {
      const int64_t hi = smul32_wide(static_cast<int32_t>(a.raw >> 1), static_cast<int32_t>(b.raw));
      p = hi * 2 + ((a.raw & 1u) ? static_cast<int64_t>(b.raw) : 0);
    } else if constexpr (std::is_same<SB, uint32_t>::value) {
      const int64_t hi = smul32_wide(static_cast<int32_t>(a.raw), static_cast<int32_t>(b.raw >> 1));
      p = hi * 2 + ((b.raw & 1u) ? static_cast<int64_t>(a.raw) : 0);
    } else {
      p = smul32_wide(static_cast<int32_t>(a.raw), static_cast<int32_t>(b.raw));
    }
  }
  constexpr int s = FA + FB - R::frac_bits;
  using RS = typename R::storage_type;
  if constexpr (s >= 0) {
    return R{saturate<RS>(shift_right_round64(p, s))};
  } else {
    return R{saturate<RS>(shift_left_sat64(p, -s))};
  }
}

// Mixed-format quotient a / b into format R: rounded to nearest (ties away from zero),
// saturated; b == 0 saturates by the sign of a. Uses a 64-bit division: setup code, not per pixel.
template <typename R, typename SA, int FA, typename SB, int FB>
constexpr R div(Fixed<SA, FA> a, Fixed<SB, FB> b) noexcept {
  // a/b in R = a.raw * 2^(R - FA + FB) / b.raw.
  constexpr int s = R::frac_bits - FA + FB;
  static_assert(s >= -62 && s <= 62, "format gap too large");
  using RS = typename R::storage_type;
  if constexpr (s >= 0) {
    return R{saturate<RS>(div_round64(shift_left_sat64(a.wide(), s), b.wide()))};
  } else {
    return R{saturate<RS>(shift_right_round64(div_round64(a.wide(), b.wide()), -s))};
  }
}

// ---- named formats -----------------------------------------------------------------------
using Q16_16 = Fixed<int32_t, 16>;   // general scalars, eye-space coordinates: +-32768, 1.5e-5
using Q8_24 = Fixed<int32_t, 24>;    // lighting accumulators: +-128, 6e-8
using Q2_30 = Fixed<int32_t, 30>;    // unit vectors, cosines: [-2, 2), 9.3e-10
using Q1_15 = Fixed<int16_t, 15>;    // 16-bit cosines / coefficients: [-1, 1)
using Q4_12 = Fixed<int16_t, 12>;    // 16-bit values in [-8, 8)
using UQ0_16 = Fixed<uint16_t, 16>;  // [0, 1) in 16 bits (specular table entries)
using UQ4_12 = Fixed<uint16_t, 12>;  // [0, 16) in 16 bits (fast-path Ip*K products)
using UQ1_15 = Fixed<uint16_t, 15>;  // [0, 2) in 16 bits (shaded channels, 1.0 = 32768)
using UQ4_28 = Fixed<uint32_t, 28>;  // [0, 16) in 32 bits (depth near / w: 1.0 at the near plane)

}  // namespace fixel
