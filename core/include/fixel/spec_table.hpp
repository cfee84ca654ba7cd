// fixel/spec_table.hpp: per-exponent specular power tables, x^n for n in [1, 2000].
//
// Owns: SpecTable (the table and its lookup), make_spec_table (constexpr builder: the same
// function fills const data at compile time, which lands in MCU flash, and builds tables at
// init on the host; tests/unit/spec_table.cpp checks the bytes are identical), and the integer
// log/exp (Q56, integer operations only, no libm) that the builder and spec_pow_q16 use.
//
// Indexing. The lookup takes u = 1 - x in Q2.30 (x = R.V or N.H, so u is carried at 2^-30,
// far better than the Q24 that n = 2000 needs) and evaluates f(u) = (1 - u)^n = x^n:
//   up  = round(u / 2^sh)           (sh per table: up < 2^20 over the table's range)
//   pos = up * m                    (32x32->32, pos < 255 * 2^24)
//   i   = pos >> 24, frac = bits 8..23 of pos; result = lerp(v[i], v[i+1], frac)  (16x16->32)
// Knot i sits at u_i = i * 2^(sh - 6) / m exactly, and v[i] = round(65536 (1 - u_i)^n) (at most
// 65535), so quantising m costs nothing: the knots are where the integer mapping puts them.
// In t = n u the knots are evenly spaced up to t_cut = -ln(theta) with theta = e^-9.5, i.e.
// u_cut = 1 - theta^(1/n); beyond it the lookup returns 0 (the table is indexed by t = n(1-x),
// REFERENCE.md section 2, which is why 256 entries are enough for every n).
//
// Size: 256 x uint16 + 12 bytes = 524 bytes per table (<= 1 KiB).
// Cost: 1 compare, 2 shifts, 1 32x32->32 and 1 16x16->32 multiply, 2 loads. No int64.
//
// Proven bound, in units of 1/255 (an 8-bit LSB), for every real n in [1, 2000] and every x:
//   lerp error      <= h^2/8 * max|f''| on the knot interval, h = t_cut/255 (t in n u units).
//                   n >= 2: |f''(t)| = (n-1)/n (1 - t/n)^(n-2) <= 1, h <= 9.5/255      -> 0.044
//                   1 < n < 2: f'' grows toward the cut-off, where (1 - t/n)^n = theta, so
//                   |f''| <= (n-1)/n theta^-((2-n)/n) and h <= n/255; the maximum over n
//                   (at n = 1.063) is                                                   -> 0.142
//   cut-off         <= theta = e^-9.5 = 7.5e-5                                          -> 0.019
//   knot rounding   <= 2^-17 -> 0.002; lerp arithmetic rounding <= 2^-17 -> 0.002
//   input rounding  |du| <= u_cut 2^-21, so |dt| <= 9.5 * 2^-21, |df| <= |dt|          -> 0.001
//   entry 0 stored as 65535 instead of 65536                                             -> 0.004
//   total <= 0.072 for n >= 2, <= 0.17 for 1 < n < 2 (issue bound 0.5). Measured over every
//   Q16 x, 2048 more Q30 x and every knot and midpoint (tests/accuracy/pow_table.cpp): 0.046.
#pragma once

#include "fixel/rsqrt.hpp"

namespace fixel {

namespace spec_detail {

constexpr int64_t kOne = int64_t{1} << 56;  // 1.0 in Q56

struct U128 {
  uint64_t hi, lo;
};
// a * b as 128 bits, from four exact 32x32->64 products.
constexpr U128 umul64_128(uint64_t a, uint64_t b) noexcept {
  const uint32_t al = static_cast<uint32_t>(a), ah = static_cast<uint32_t>(a >> 32);
  const uint32_t bl = static_cast<uint32_t>(b), bh = static_cast<uint32_t>(b >> 32);
  const uint64_t ll = umul32_wide(al, bl), lh = umul32_wide(al, bh);
  const uint64_t hl = umul32_wide(ah, bl), hh = umul32_wide(ah, bh);
  const uint64_t mid = (ll >> 32) + (lh & 0xFFFFFFFFu) + (hl & 0xFFFFFFFFu);
  return {hh + (lh >> 32) + (hl >> 32) + (mid >> 32), (ll & 0xFFFFFFFFu) | (mid << 32)};
}
// floor(a * b / 2^s) for s in [1, 127]; saturates to UINT64_MAX if it does not fit.
constexpr uint64_t umul64_shift(uint64_t a, uint64_t b, int s) noexcept {
  const U128 p = umul64_128(a, b);
  if (s >= 64) return shr64(p.hi, s - 64);
  if (shr64(p.hi, s) != 0) return ~uint64_t{0};
  return shr64(p.lo, s) | shl64(p.hi, 64 - s);
}
// Signed Q56 product, truncated toward zero.
constexpr int64_t mul56(int64_t a, int64_t b) noexcept {
  const bool neg = (a < 0) != (b < 0);
  const uint64_t r = umul64_shift(static_cast<uint64_t>(a < 0 ? -a : a),
                                  static_cast<uint64_t>(b < 0 ? -b : b), 56);
  return neg ? -static_cast<int64_t>(r) : static_cast<int64_t>(r);
}
// floor(num * 2^56 / den) for 0 <= num < den < 2^62, by restoring division.
constexpr int64_t div56(int64_t num, int64_t den) noexcept {
  uint64_t r = static_cast<uint64_t>(num), q = 0;
  const uint64_t d = static_cast<uint64_t>(den);
  for (int i = 0; i < 56; ++i) {
    r <<= 1;
    q <<= 1;
    if (r >= d) {
      r -= d;
      q |= 1;
    }
  }
  return static_cast<int64_t>(q);
}
// 2 atanh(z) = ln((1 + z)/(1 - z)) for |z| <= 1/3, Q56.
constexpr int64_t two_atanh56(int64_t z) noexcept {
  const int64_t z2 = mul56(z, z);
  int64_t term = z, sum = z;
  for (int64_t k = 3; term != 0 && k < 200; k += 2) {
    term = mul56(term, z2);
    sum += term / k;
  }
  return 2 * sum;
}
constexpr int64_t kLn2 = two_atanh56(kOne / 3);  // ln 2 = 2 atanh(1/3)
constexpr int64_t kSqrt2 = static_cast<int64_t>(detail::isqrt64(uint64_t{1} << 63) << 25);

// ln(y) for y = y56 * 2^-56 in (0, 1], Q56 (<= 0). y56 <= 0 is treated as the smallest y.
constexpr int64_t ln56(int64_t y56) noexcept {
  if (y56 <= 0) y56 = 1;
  int k = 0;
  uint64_t m = static_cast<uint64_t>(y56);
  while (m < static_cast<uint64_t>(kOne)) {
    m <<= 1;
    ++k;
  }
  if (m > static_cast<uint64_t>(kSqrt2)) {  // m in [1/sqrt2, sqrt2) keeps |z| <= 0.172
    m >>= 1;
    --k;
  }
  const int64_t mi = static_cast<int64_t>(m);
  const int64_t num = mi - kOne, den = mi + kOne;
  const int64_t z = num >= 0 ? div56(num, den) : -div56(-num, den);
  return two_atanh56(z) - k * kLn2;
}

// e^-a for a = a56 * 2^-56 >= 0, Q56.
constexpr int64_t exp_neg56(int64_t a56) noexcept {
  if (a56 <= 0) return kOne;
  if (a56 > 45 * kOne) return 0;  // e^-45 < 2^-64
  const int64_t k = a56 / kLn2;
  const int64_t r = a56 - k * kLn2;  // [0, ln 2)
  int64_t sum = kOne, term = kOne;
  for (int64_t j = 1; term != 0 && j < 60; ++j) {
    term = mul56(term, r) / j;
    sum += (j & 1) ? -term : term;
  }
  if (k >= 62) return 0;
  return shift_right_round64(sum, static_cast<int>(k));
}

// y^n for y = y56 * 2^-56 in [0, 1] and n = n_q16 * 2^-16 >= 1, Q56 (error ~1e-12).
constexpr int64_t pow56(int64_t y56, uint32_t n_q16) noexcept {
  if (y56 <= 0) return 0;
  if (y56 >= kOne) return kOne;
  const int64_t l = -ln56(y56);  // > 0
  const uint64_t a = umul64_shift(static_cast<uint64_t>(l), n_q16, 16);
  if (a > static_cast<uint64_t>(45 * kOne)) return 0;
  return exp_neg56(static_cast<int64_t>(a));
}

constexpr int bit_length(uint32_t v) noexcept {
  int b = 0;
  while (v != 0) {
    v >>= 1;
    ++b;
  }
  return b;
}

}  // namespace spec_detail

// SpecTable::lookup with the table's fields by value: the span loop takes one per span (its
// pixel stores may alias the table, so the fields would otherwise be reloaded per pixel).
// up >= up_limit is tested as u >= u_stop = up_limit 2^sh - half (< 2^31: up_limit 2^sh <
// u_cut + 2^sh), before the rounding: most pixels are beyond the cut-off.
struct SpecCursor {
  const uint16_t* v;
  uint32_t half;    // 2^sh / 2, the rounding of up
  uint32_t u_stop;  // u >= u_stop: 0
  uint32_t m;
  uint32_t sh;

  // u as int32, or as int64 for a wider u (an unsaturated 1 - R.V, phong_u_wide).
  template <class I>
  __attribute__((always_inline)) constexpr uint32_t operator()(I u_q30) const noexcept {
    static_assert(std::is_same<I, int32_t>::value || std::is_same<I, int64_t>::value, "int32 or int64");
    if (u_q30 >= static_cast<I>(u_stop)) return 0;
    if (u_q30 <= 0) return v[0];
    return inside(static_cast<uint32_t>(u_q30));
  }
  constexpr uint32_t inside(uint32_t u) const noexcept {  // 0 < u < u_stop
    const uint32_t up = (u + half) >> sh;
    const uint32_t pos = up * m;
    const uint32_t i = pos >> 24, fr = (pos >> 8) & 0xFFFFu;
    const uint32_t a = v[i], b = v[i + 1];
    return a - (((a - b) * fr + 0x8000u) >> 16);
  }
};

struct SpecTable {
  static constexpr int kEntries = 256;
  static constexpr uint32_t kMinExponentQ16 = 1u << 16;     // n = 1
  static constexpr uint32_t kMaxExponentQ16 = 2000u << 16;  // n = 2000

  uint16_t v[kEntries];  // (1 - u_i)^n at knot i, Q0.16 (65535 stands for 1.0)
  uint32_t n_q16;        // the exponent, Q16.16
  uint32_t up_limit;     // up >= up_limit: beyond the cut-off, the result is 0
  uint32_t m;            // pos = up * m
  uint8_t sh;            // up = round(u / 2^sh)
  uint8_t reserved[3];

  // x^n as Q0.16 (65535 ~ 1.0) from u = 1 - x in Q2.30. u <= 0 (x >= 1) gives v[0];
  // u >= 1 (x <= 0) gives 0. Monotonic non-increasing in u.
  constexpr uint32_t lookup(int32_t u_q30) const noexcept { return cursor()(u_q30); }
  constexpr SpecCursor cursor() const noexcept {
    return {v, (1u << sh) >> 1, (up_limit << sh) - ((1u << sh) >> 1), m, sh};
  }
};

// Builds the table for exponent n = n_q16 / 65536, clamped to [1, 2000]. Integer arithmetic
// only, so it gives the same bytes at compile time and at run time.
constexpr SpecTable make_spec_table(uint32_t n_q16) noexcept {
  using namespace spec_detail;
  if (n_q16 < SpecTable::kMinExponentQ16) n_q16 = SpecTable::kMinExponentQ16;
  if (n_q16 > SpecTable::kMaxExponentQ16) n_q16 = SpecTable::kMaxExponentQ16;
  SpecTable t{};
  t.n_q16 = n_q16;
  // u_cut = 1 - e^(-T/n), T = 9.5: where (1-u)^n = e^-9.5 = 7.5e-5 (0.019 / 255).
  constexpr int64_t kT = 19 * (kOne / 2);
  const int64_t a = (kT / static_cast<int64_t>(n_q16)) << 16;
  const int64_t ucut56 = kOne - exp_neg56(a);
  uint32_t ucut30 = static_cast<uint32_t>(ucut56 >> 26) + 1;
  if (ucut30 > (1u << 30)) ucut30 = 1u << 30;
  const int bits = bit_length(ucut30);
  t.sh = static_cast<uint8_t>(bits > 20 ? bits - 20 : 0);
  t.up_limit = (ucut30 + (1u << t.sh) - 1) >> t.sh;  // ceil
  t.m = static_cast<uint32_t>((uint64_t{255} << 24) / t.up_limit);
  // Knot i: u_i = i * 2^(sh + 50) / m in Q56 (exact quotient split to stay inside 64 bits).
  const uint64_t num = uint64_t{1} << (t.sh + 50);
  const uint64_t q = num / t.m, rem = num % t.m;
  for (int i = 0; i < SpecTable::kEntries; ++i) {
    const uint64_t ui = q * static_cast<uint64_t>(i) + (rem * static_cast<uint64_t>(i)) / t.m;
    const int64_t y = kOne - static_cast<int64_t>(ui);
    const int64_t f = pow56(y, n_q16);
    const int64_t r = (f + (int64_t{1} << 39)) >> 40;
    t.v[i] = static_cast<uint16_t>(r > 65535 ? 65535 : (r < 0 ? 0 : r));
  }
  return t;
}

// Run-time build (host init, or MCU init when the exponent is not known at compile time).
// Same function, same bytes; defined in spec_table.cpp so that it is not inlined everywhere.
void build_spec_table(uint32_t n_q16, SpecTable& out) noexcept;

// x^n directly (no table) as Q0.16, from u = 1 - x in Q2.30: the slow exact path (64-bit
// division and 128-bit products: setup code, or the fallback when a material has no table).
constexpr uint32_t spec_pow_q16(int32_t u_q30, uint32_t n_q16) noexcept {
  if (u_q30 <= 0) return 65535;
  if (u_q30 >= (1 << 30)) return 0;
  const int64_t y = spec_detail::kOne - (static_cast<int64_t>(u_q30) << 26);
  const int64_t r = (spec_detail::pow56(y, n_q16) + (int64_t{1} << 39)) >> 40;
  return static_cast<uint32_t>(r > 65535 ? 65535 : r);
}

}  // namespace fixel
