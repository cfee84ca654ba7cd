// fixel/turn.hpp: angles in turns and their sine and cosine, without float.
//
// Owns: Turn (an angle as a Q0.32 fraction of a full turn, wrapping modulo one turn), the
// quarter-wave sine table and sin_turn / cos_turn / sincos_turn.
//
// Angles: Turn::raw is the angle in units of 2^-32 turn (one turn = 2 pi rad = 360 degrees =
// 2^32, so 90 degrees is 2^30). Unsigned arithmetic wraps exactly like angles do: adding,
// subtracting and multiplying by a frame number never overflow into a wrong angle, and a
// negative angle is the same raw value as its positive equivalent (-90 degrees = 3 * 2^30).
// Resolution 2^-32 turn = 1.46e-9 rad.
//
// Method: a table of sin(pi/2 * i/256), i = 0..256 (a quarter wave, 1024 intervals per turn),
// Q2.30 (1.0 = 2^30), built at compile time with integer arithmetic only (a Q62 Taylor series,
// no libm); the other quadrants by symmetry, so sin(a) = sin(1/2 turn - a) = -sin(-a) hold
// exactly. Between knots: linear interpolation on the low 22 bits of the quadrant position,
// one exact 32x32->64 product (four MULS on Cortex-M0, no __aeabi_lmul), no division.
//
// Bound, against sin(2 pi raw / 2^32) in double, for every raw:
//   interpolation   <= h^2/8 * max|sin''| = (pi/512)^2 / 8 = 4.706e-6   (h = pi/512 rad)
//   knot rounding   <= 2^-31, interpolation rounding <= 2^-31            (9.3e-10)
//   total           |err| <= 4.71e-6 < 2^-17 (7.63e-6); cos_turn the same (it is sin_turn
//   a quarter turn on). The interpolation error scales with |sin''| = |sin|, so a small sine is
//   also right relatively: |err| <= 1e-5 |sin(a)| + 2e-9 (for the Camera's fov and spot cones).
// Measured by tests/unit/turn.cpp over every knot and midpoint and 10^5 random angles.
// Size: 257 x 4 = 1028 bytes of table.
#pragma once

#include <stdint.h>

#include "fixel/spec_table.hpp"  // spec_detail::umul64_shift: the 128-bit product of the builder

namespace fixel {

// An angle as a fraction of a full turn, Q0.32 (raw / 2^32 turn), wrapping modulo one turn.
struct Turn {
  uint32_t raw;

  static constexpr Turn from_raw(uint32_t r) noexcept { return Turn{r}; }
  // num/den of a turn, rounded to the nearest 2^-32 turn (0 < den < 2^31; any num: whole
  // turns drop out): Turn::ratio(1, 4) is a quarter turn, Turn::ratio(k, 60) the k-th of 60.
  static constexpr Turn ratio(int64_t num, int64_t den) noexcept {
    const int64_t rest = num % den;  // |rest| < den < 2^31, so rest * 2^32 fits
    const int64_t frac = div_round64(rest * (int64_t{1} << 32), den);
    return Turn{static_cast<uint32_t>(static_cast<uint64_t>(frac))};  // modulo one turn
  }
  // An angle in whole degrees (any sign), rounded to the nearest 2^-32 turn.
  static constexpr Turn degrees(int32_t deg) noexcept { return ratio(deg, 360); }

  friend constexpr Turn operator+(Turn a, Turn b) noexcept { return Turn{a.raw + b.raw}; }
  friend constexpr Turn operator-(Turn a, Turn b) noexcept { return Turn{a.raw - b.raw}; }
  friend constexpr Turn operator-(Turn a) noexcept { return Turn{0u - a.raw}; }
  // k times the angle, modulo one turn (k-th frame of a constant step).
  friend constexpr Turn operator*(Turn a, uint32_t k) noexcept { return Turn{a.raw * k}; }
  // Half the angle, the raw value halved (rounded down): half of a wrapped angle is taken in
  // [0, 1/2) turn, so fov_y / 2 for a field of view below a full turn.
  constexpr Turn half() const noexcept { return Turn{raw >> 1}; }
  friend constexpr bool operator==(Turn a, Turn b) noexcept { return a.raw == b.raw; }
  friend constexpr bool operator!=(Turn a, Turn b) noexcept { return a.raw != b.raw; }
};

struct SinCos {
  Q2_30 sin, cos;
};

namespace trig_detail {

constexpr int kQuarterBits = 8;                  // 256 intervals per quarter turn
constexpr int kQuarterEntries = (1 << kQuarterBits) + 1;
constexpr int kFracBits = 30 - kQuarterBits;     // position inside an interval, Q0.22
constexpr uint64_t kHalfPiQ62 = 0x6487ED5110B4611Aull;  // pi/2 * 2^62, rounded

struct SinQuarter {
  uint32_t v[kQuarterEntries];  // sin(pi/2 * i/256), Q2.30
};

// sin(x) for x = x62 * 2^-62 in [0, pi/2], Q62: the Taylor series, terms shrinking from the
// second on (x <= 1.58), truncated products: the sum is within a few 2^-62 of sin(x).
constexpr uint64_t sin_q62(uint64_t x62) noexcept {
  const uint64_t x2 = spec_detail::umul64_shift(x62, x62, 62);
  uint64_t term = x62, sum = x62;
  for (uint64_t k = 1; term != 0 && k < 40; ++k) {
    term = spec_detail::umul64_shift(term, x2, 62) / ((2 * k) * (2 * k + 1));
    sum = (k & 1) ? sum - term : sum + term;
  }
  return sum;
}

constexpr SinQuarter make_sin_quarter() noexcept {
  SinQuarter t{};
  constexpr uint64_t step = kHalfPiQ62 >> kQuarterBits, step_rest = kHalfPiQ62 & ((1u << kQuarterBits) - 1);
  for (uint32_t i = 0; i < kQuarterEntries; ++i) {
    const uint64_t x = step * i + ((step_rest * i) >> kQuarterBits);  // pi/2 * i/256, Q62
    const uint64_t s = (sin_q62(x) + (uint64_t{1} << 31)) >> 32;     // rounded to Q30
    t.v[i] = static_cast<uint32_t>(s > (1u << 30) ? (1u << 30) : s);
  }
  return t;
}
inline constexpr SinQuarter kSinQuarter = make_sin_quarter();

// sin(pi/2 * p / 2^30) for p in [0, 2^30], Q2.30, interpolated between the knots.
constexpr int32_t sin_quarter(uint32_t p) noexcept {
  const uint32_t i = p >> kFracBits;
  if (i >= kQuarterEntries - 1) return static_cast<int32_t>(kSinQuarter.v[kQuarterEntries - 1]);
  const uint32_t frac = p & ((1u << kFracBits) - 1);
  const uint32_t a = kSinQuarter.v[i], b = kSinQuarter.v[i + 1];  // b >= a: increasing
  const uint64_t d = umul32_wide(b - a, frac) + (uint64_t{1} << (kFracBits - 1));
  return static_cast<int32_t>(a + static_cast<uint32_t>(d >> kFracBits));
}

}  // namespace trig_detail

// sin(a), Q2.30 in [-1, 1] (1.0 = 2^30); |err| <= 4.71e-6 (header comment).
constexpr Q2_30 sin_turn(Turn a) noexcept {
  using namespace trig_detail;
  constexpr uint32_t kQuarter = 1u << 30;
  const uint32_t q = a.raw >> 30, p = a.raw & (kQuarter - 1);
  const int32_t s = sin_quarter((q & 1u) ? kQuarter - p : p);  // quadrants 1, 3 run backward
  return Q2_30::from_raw(q >= 2 ? -s : s);
}
// cos(a) = sin(a + 1/4 turn), Q2.30; the same bound.
constexpr Q2_30 cos_turn(Turn a) noexcept { return sin_turn(Turn{a.raw + (1u << 30)}); }
constexpr SinCos sincos_turn(Turn a) noexcept { return {sin_turn(a), cos_turn(a)}; }

}  // namespace fixel
