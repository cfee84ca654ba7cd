// Unit tests for fixel/fixed.hpp: conversions, rounding, saturation, exact wide products.
#include "fixel/fixed.hpp"
#include "fixel/raster_triangle.hpp"

#include <cmath>
#include <cstdint>
#include <random>

#include "fixel_catch.hpp"

using namespace fixel;

TEST_CASE("portable 32x32->64 product equals the native one") {
  std::mt19937_64 rng(12345);
  for (int i = 0; i < 200000; ++i) {
    const uint32_t a = static_cast<uint32_t>(rng()), b = static_cast<uint32_t>(rng());
    REQUIRE(umul32_wide_portable(a, b) == static_cast<uint64_t>(a) * b);
    const int32_t sa = static_cast<int32_t>(a), sb = static_cast<int32_t>(b);
    REQUIRE(smul32_wide(sa, sb) == static_cast<int64_t>(sa) * sb);
    REQUIRE(smul32_wide_portable(sa, sb) == static_cast<int64_t>(sa) * sb);
  }
  const uint32_t edge[] = {0u, 1u, 0xFFFFu, 0x10000u, 0x7FFFFFFFu, 0x80000000u, 0xFFFFFFFFu};
  for (uint32_t a : edge)
    for (uint32_t b : edge) {
      CHECK(umul32_wide_portable(a, b) == static_cast<uint64_t>(a) * b);
      CHECK(smul32_wide_portable(static_cast<int32_t>(a), static_cast<int32_t>(b)) ==
            static_cast<int64_t>(static_cast<int32_t>(a)) * static_cast<int32_t>(b));
    }
}

TEST_CASE("portable 32x16->64 product equals the native one") {
  std::mt19937_64 rng(777);
  for (int i = 0; i < 200000; ++i) {
    const int32_t a = static_cast<int32_t>(static_cast<uint32_t>(rng()));
    const int16_t b = static_cast<int16_t>(static_cast<uint16_t>(rng()));
    REQUIRE(smul32x16_wide_portable(a, b) == static_cast<int64_t>(a) * b);
    REQUIRE(smul32x16_wide(a, b) == static_cast<int64_t>(a) * b);
  }
  const int32_t ea[] = {0, 1, -1, 0xFFFF, 0x10000, -0x10000, INT32_MAX, INT32_MIN};
  const int16_t eb[] = {0, 1, -1, INT16_MAX, INT16_MIN};
  for (int32_t a : ea)
    for (int16_t b : eb) CHECK(smul32x16_wide_portable(a, b) == static_cast<int64_t>(a) * b);
}

TEST_CASE("the 32x16 dot product from 16-bit halves equals the native one") {
  std::mt19937_64 rng(31337);
  auto i32 = [&] { return static_cast<int32_t>(static_cast<uint32_t>(rng())); };
  auto i16 = [&] { return static_cast<int16_t>(static_cast<uint16_t>(rng())); };
  auto native = [](int32_t a0, int32_t a1, int32_t a2, int16_t b0, int16_t b1, int16_t b2) {
    return int64_t{a0} * b0 + int64_t{a1} * b1 + int64_t{a2} * b2;
  };
  for (int i = 0; i < 200000; ++i) {
    const int32_t a0 = i32(), a1 = i32(), a2 = i32();
    const int16_t b0 = i16(), b1 = i16(), b2 = i16();
    REQUIRE(dot3_32x16_wide_portable(a0, a1, a2, b0, b1, b2) == native(a0, a1, a2, b0, b1, b2));
    REQUIRE(dot3_32x16_wide(a0, a1, a2, b0, b1, b2) == native(a0, a1, a2, b0, b1, b2));
  }
  // The extremes: every product at its largest magnitude, of either sign.
  for (int32_t a : {INT32_MIN, INT32_MAX, -1, 0xFFFF, -0x10000})
    for (int16_t b : {int16_t{INT16_MIN}, int16_t{INT16_MAX}, int16_t{-1}})
      CHECK(dot3_32x16_wide_portable(a, a, a, b, b, b) == native(a, a, a, b, b, b));
}

TEST_CASE("the small-operand product takes either path and equals the native one") {
  std::mt19937_64 rng(4242);
  for (int i = 0; i < 200000; ++i) {
    const int32_t a = static_cast<int32_t>(static_cast<uint32_t>(rng()));
    // Half the b fit int16 (the two-multiply path), half do not.
    const int32_t b = (i & 1) != 0 ? static_cast<int16_t>(static_cast<uint16_t>(rng()))
                                   : static_cast<int32_t>(static_cast<uint32_t>(rng()));
    REQUIRE(smul32_wide_small_portable(a, b) == static_cast<int64_t>(a) * b);
    REQUIRE(smul32_wide_small(a, b) == static_cast<int64_t>(a) * b);
  }
  const int32_t e[] = {0, 1, -1, INT16_MAX, INT16_MIN, INT16_MAX + 1, INT16_MIN - 1, INT32_MAX, INT32_MIN};
  for (int32_t a : e)
    for (int32_t b : e) CHECK(smul32_wide_small_portable(a, b) == static_cast<int64_t>(a) * b);
}

TEST_CASE("shift_right_round64 rounds half up, including near INT64 limits") {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 100000; ++i) {
    const int64_t v = static_cast<int64_t>(rng()) >> (rng() % 40);
    const int s = 1 + static_cast<int>(rng() % 62);
    // floor((v + 2^(s-1)) / 2^s) computed with long double-free integer math
    const __int128 want = ((__int128)v + ((__int128)1 << (s - 1))) >> s;
    REQUIRE(shift_right_round64(v, s) == static_cast<int64_t>(want));
  }
  CHECK(shift_right_round64(INT64_MAX, 1) == static_cast<int64_t>(((__int128)INT64_MAX + 1) >> 1));
  CHECK(shift_right_round64(INT64_MIN, 62) == -2);
  CHECK(shift_right_round64(3, 1) == 2);    // 1.5 -> 2
  CHECK(shift_right_round64(-3, 1) == -1);  // -1.5 -> -1 (half up)
  CHECK(shift_right_round64(-5, 2) == -1);  // -1.25 -> -1
}

TEST_CASE("variable 64-bit shifts on halves match the plain shifts") {
  std::mt19937_64 rng(99);
  for (int i = 0; i < 100000; ++i) {
    const uint64_t v = rng();
    const int s = static_cast<int>(rng() % 64);
    REQUIRE(shl64(v, s) == (v << s));
    REQUIRE(shr64(v, s) == (v >> s));
  }
}

TEST_CASE("conversions round half up and saturate") {
  CHECK(Q16_16::from_int(3).raw == 3 * 65536);
  CHECK(Q16_16::from_int(40000).raw == INT32_MAX);  // saturates instead of wrapping
  CHECK(Q16_16::from_int(-40000).raw == INT32_MIN);
  CHECK(Q1_15::from_int(1).raw == INT16_MAX);       // 1.0 is not representable in Q1.15
  CHECK(Q16_16::ratio(3, 4).raw == 49152);
  CHECK(Q16_16::ratio(1, 3).raw == 21845);          // 21845.33 -> 21845
  CHECK(Q16_16::ratio(2, 3).raw == 43691);          // 43690.67 -> 43691
  // Narrowing: Q2.30 -> Q1.15 rounds half up.
  CHECK(Q2_30::from_raw(3 << 14).to<Q1_15>().raw == 2);       // 1.5 ulp -> 2
  CHECK(Q2_30::from_raw(-(3 << 14)).to<Q1_15>().raw == -1);   // -1.5 ulp -> -1
  CHECK(Q2_30::from_raw(INT32_MAX).to<Q1_15>().raw == INT16_MAX);  // 2 - eps saturates
  CHECK(Q1_15::from_raw(-32768).to<Q2_30>().raw == -(1 << 30));
  CHECK(Q16_16::from_raw(0x7FFF0000).to<Q8_24>().raw == INT32_MAX);  // 32767 -> saturate
  CHECK(UQ0_16::from_raw(65535).to<Q1_15>().raw == 32767);    // 0.99998 -> 32767.5 -> sat
  CHECK(Q16_16::from_raw(-65536).to<UQ0_16>().raw == 0);      // negative -> 0 for unsigned
  CHECK(Q16_16::from_raw(98304).to_int_round() == 2);  // 1.5
  CHECK(Q16_16::from_raw(-98304).to_int_round() == -1);
  CHECK(Q16_16::from_raw(-98304).to_int_floor() == -2);
}

TEST_CASE("add, subtract, negate saturate at the storage limits") {
  const Q16_16 big = Q16_16::max(), small = Q16_16::min();
  CHECK((big + Q16_16::from_int(1)).raw == INT32_MAX);
  CHECK((small - Q16_16::from_int(1)).raw == INT32_MIN);
  CHECK((-small).raw == INT32_MAX);
  CHECK((Q16_16::from_int(5) - Q16_16::from_int(7)).raw == -2 * 65536);
  const Q1_15 a = Q1_15::from_raw(30000), b = Q1_15::from_raw(10000);
  CHECK((a + b).raw == INT16_MAX);
  CHECK((-a - b).raw == INT16_MIN);
}

TEST_CASE("multiply rounds half up and saturates; matches exact rational") {
  std::mt19937 rng(3);
  for (int i = 0; i < 100000; ++i) {
    const int32_t ra = static_cast<int32_t>(rng()) >> (rng() % 20);
    const int32_t rb = static_cast<int32_t>(rng()) >> (rng() % 20);
    const Q16_16 p = Q16_16::from_raw(ra) * Q16_16::from_raw(rb);
    __int128 want = ((__int128)ra * rb + (1 << 15)) >> 16;
    if (want > INT32_MAX) want = INT32_MAX;
    if (want < INT32_MIN) want = INT32_MIN;
    REQUIRE(p.raw == static_cast<int32_t>(want));
  }
  CHECK((Q1_15::from_raw(-32768) * Q1_15::from_raw(-32768)).raw == INT16_MAX);  // (-1)^2 saturates
  // Mixed formats: Q2.30 x UQ0.16 -> Q8.24
  const Q8_24 m = mul<Q8_24>(Q2_30::from_raw(1 << 29), UQ0_16::from_raw(32768));  // 0.5 * 0.5
  CHECK(m.raw == (1 << 22));
  // uint32 storage operand keeps the product exact
  using UQ16 = Fixed<uint32_t, 16>;
  const Q16_16 u = mul<Q16_16>(UQ16::from_raw(0xFFFFFFFFu), Q16_16::from_raw(-65536));
  CHECK(u.raw == INT32_MIN);  // -65536 saturates
  const Q16_16 u2 = mul<Q16_16>(UQ16::from_raw(0x80000001u), Q2_30::from_raw(-(1 << 14)));
  CHECK(u2.raw == static_cast<int32_t>((-(int64_t)0x80000001 * (1 << 14) + (1LL << 29)) >> 30));
}

TEST_CASE("divide rounds to nearest and saturates on overflow and on zero") {
  CHECK((Q16_16::from_int(1) / Q16_16::from_int(3)).raw == 21845);
  CHECK((Q16_16::from_int(-2) / Q16_16::from_int(3)).raw == -43691);
  CHECK((Q16_16::from_int(1) / Q16_16::zero()).raw == INT32_MAX);
  CHECK((Q16_16::from_int(-1) / Q16_16::zero()).raw == INT32_MIN);
  CHECK((Q16_16::zero() / Q16_16::zero()).raw == 0);
  CHECK((Q16_16::from_int(30000) / Q16_16::ratio(1, 100)).raw == INT32_MAX);
  CHECK(div<Q2_30>(Q16_16::from_int(1), Q16_16::from_int(4)).raw == (1 << 28));
  std::mt19937 rng(5);
  for (int i = 0; i < 20000; ++i) {
    const int32_t a = static_cast<int32_t>(rng() % 2000001) - 1000000;
    int32_t b = static_cast<int32_t>(rng() % 2000001) - 1000000;
    if (b == 0) b = 1;
    const double want = std::round(static_cast<double>(a) * 65536.0 / b);
    const double got = (Q16_16::from_raw(a) / Q16_16::from_raw(b)).raw;
    if (std::fabs(want) < 2e9) REQUIRE(std::fabs(got - want) <= 0.5 + 1e-9);
  }
}

TEST_CASE("constexpr evaluation works") {
  constexpr Q16_16 a = Q16_16::ratio(5, 2) * Q16_16::from_int(2);
  static_assert(a.raw == 5 * 65536, "2.5 * 2 = 5");
  constexpr int64_t p = smul32_wide(-123456789, 987654321);
  static_assert(p == -123456789LL * 987654321LL, "exact product");
  CHECK(a.to_int_round() == 5);
}

#include "model/fixed_convert.hpp"

TEST_CASE("fixed_convert: range checks report failure, rounding to nearest") {
  Q16_16 q{};
  CHECK(to_fixed(1.5, q));
  CHECK(q.raw == 98304);
  CHECK(to_fixed(-1.0 / 65536 * 0.5, q));  // -0.5 ulp rounds half up to 0
  CHECK(q.raw == 0);
  CHECK_FALSE(to_fixed(40000.0, q));
  CHECK(q.raw == INT32_MAX);
  CHECK_FALSE(to_fixed(-1e300, q));
  CHECK(q.raw == INT32_MIN);
  CHECK_FALSE(to_fixed(std::nan(""), q));
  CHECK(q.raw == 0);
  UQ0_16 u{};
  CHECK_FALSE(to_fixed(-0.1, u));
  CHECK(u.raw == 0);
  CHECK(to_double(Q2_30::from_raw(1 << 29)) == 0.5);
  Vec3<Q2_30> v{};
  CHECK(to_fixed(0.0, 1.0, -1.0, v));
  CHECK(v.y.raw == (1 << 30));
  CHECK_FALSE(to_fixed(0.0, 2.5, 0.0, v));
}

TEST_CASE("udiv64_32 (portable and native) and div_round64_den32 equal the 64-bit divisions") {
  std::mt19937_64 rng(64);
  for (int i = 0; i < 300000; ++i) {
    const int dbits = 1 + static_cast<int>(rng() % 32);
    uint32_t d = static_cast<uint32_t>(rng() >> (64 - dbits)) | (1u << (dbits - 1));
    if (i % 17 == 0) d = 0xFFFFFFFFu - static_cast<uint32_t>(rng() % 3);
    // n with n / d < 2^32: the high word below d.
    const uint64_t hi = d == 1 ? 0 : rng() % d;
    const uint64_t n = (hi << 32) | (rng() & 0xFFFFFFFFu);
    uint32_t r = 0, r2 = 0;
    const uint32_t q = fixel::udiv64_32_portable(n, d, &r);
    REQUIRE(q == n / d);
    REQUIRE(r == n % d);
    REQUIRE(fixel::udiv64_32(n, d, &r2) == q);
    REQUIRE(r2 == r);
    const int64_t num = static_cast<int64_t>(rng() >> (1 + rng() % 40)) * (i % 2 == 0 ? 1 : -1);
    REQUIRE(fixel::div_round64_den32(num, d, true) == fixel::div_round64(num, d));
    REQUIRE(fixel::div_round64_den32(num, d) == fixel::div_round64(num, d));
    REQUIRE(fixel::div64_den32(num, d, true) == num / static_cast<int64_t>(d));
    REQUIRE(fixel::div64_den32(num, d) == num / static_cast<int64_t>(d));
  }
  CHECK(fixel::div64_den32(INT64_MIN, 0xFFFFFFFF, true) == INT64_MIN / 0xFFFFFFFF);
  CHECK(fixel::div64_den32(-7, 2, true) == -3);  // truncation toward zero, as C++'s /
}

TEST_CASE("the portable 64-bit divisions (any quotient, any divisor) equal the native ones") {
  std::mt19937_64 rng(6464);
  for (int i = 0; i < 300000; ++i) {
    // |num| < 2^62, div_round64's range.
    const int64_t num = static_cast<int64_t>(rng() >> (2 + rng() % 61)) * (i % 2 == 0 ? 1 : -1);
    // Divisors below and above 2^32, both signs: the restoring path as well as the 64/32 one.
    int64_t den = static_cast<int64_t>(rng() >> (1 + rng() % 63)) * (i % 3 == 0 ? -1 : 1);
    if (den == 0) den = 1;
    REQUIRE(fixel::div_round64_portable(num, den) == fixel::div_round64(num, den));
    REQUIRE(fixel::div64_den32(num, den, true) == num / den);
    const uint64_t n = rng();
    const uint32_t d = static_cast<uint32_t>(rng() >> (32 + rng() % 32)) | 1u;
    uint32_t r = 0;
    REQUIRE(fixel::udiv64_by32_portable(n, d, &r) == n / d);
    REQUIRE(r == n % d);
    REQUIRE(fixel::udiv64_portable(n, static_cast<uint64_t>(den < 0 ? -den : den)) ==
            n / static_cast<uint64_t>(den < 0 ? -den : den));
    REQUIRE(fixel::floor_div_by32(num, d) == fixel::floor_div(num, d));
    const int32_t sd = static_cast<int32_t>(d) == 0 ? 1 : static_cast<int32_t>(d);
    REQUIRE(fixel::sdiv64_by32(num, sd) == num / sd);
  }
  CHECK(fixel::div_round64_portable(5, 0) == INT64_MAX);
  CHECK(fixel::div_round64_portable(-7, 2) == -4);  // ties away from zero, as div_round64
  CHECK(fixel::div_round64_portable(7, -2) == -4);
}

TEST_CASE("the portable 64x32 product equals the native one wherever that fits int64") {
  std::mt19937_64 rng(6432);
  for (int i = 0; i < 300000; ++i) {
    const int bbits = 1 + static_cast<int>(rng() % 32);
    const uint32_t b = static_cast<uint32_t>(rng() >> (64 - bbits));
    // |a| < 2^(62 - bbits): the product fits int64.
    const int64_t a = static_cast<int64_t>(rng() >> (2 + bbits + rng() % 20)) * (i % 2 == 0 ? 1 : -1);
    REQUIRE(fixel::smul64x32_portable(a, b) == a * static_cast<int64_t>(b));
    REQUIRE(fixel::smul64x32(a, b) == a * static_cast<int64_t>(b));
  }
}
