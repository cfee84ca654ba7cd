// Unit tests for fixel/rsqrt.hpp: seed + Newton rsqrt, reciprocal, normalisation, cos_q30.
#include "fixel/rsqrt.hpp"

#include <cmath>
#include <random>

#include "fixel_catch.hpp"

using namespace fixel;

namespace {
double value(ScaleFactor s) { return std::ldexp(static_cast<double>(s.mant), -(30 + s.exp)); }
}  // namespace

TEST_CASE("rsqrt_q: relative error <= 1e-6 on every seed interval and random inputs") {
  double worst = 0;
  auto check = [&](uint64_t raw, int frac) {
    const double x = std::ldexp(static_cast<double>(raw), -frac);
    const double got = value(rsqrt_q(raw, frac));
    const double rel = std::fabs(got * std::sqrt(x) - 1.0);
    worst = std::max(worst, rel);
    return rel;
  };
  // Both ends and the middle of every seed interval, for even and odd exponents.
  for (uint32_t i = 32; i < 128; ++i)
    for (uint32_t off : {0u, 1u, 1u << 24, (1u << 25) - 1})
      for (int frac : {0, 1, 30, 31}) REQUIRE(check((static_cast<uint64_t>(i) << 25) + off, frac) <= 1e-6);
  std::mt19937_64 rng(2024);
  for (int i = 0; i < 200000; ++i) {
    const uint64_t raw = (rng() >> (rng() % 63)) | 1;
    REQUIRE(check(raw, static_cast<int>(rng() % 63)) <= 1e-6);
  }
  for (uint64_t raw : {1ull, 2ull, 3ull, 4ull, 0xFFFFFFFFull, 1ull << 32, (1ull << 63) - 1}) REQUIRE(check(raw, 0) <= 1e-6);
  WARN("rsqrt max relative error: " << worst);
  CHECK(worst <= 1e-6);
  CHECK(rsqrt_q(0, 30).mant == 0);  // defined: zero input gives a zero factor
}

TEST_CASE("recip_q: relative error <= 1e-6") {
  std::mt19937_64 rng(77);
  double worst = 0;
  for (int i = 0; i < 100000; ++i) {
    const uint64_t raw = (rng() >> (rng() % 63)) | 1;
    const int frac = static_cast<int>(rng() % 40);
    const double x = std::ldexp(static_cast<double>(raw), -frac);
    worst = std::max(worst, std::fabs(value(recip_q(raw, frac)) * x - 1.0));
  }
  WARN("recip max relative error: " << worst);
  CHECK(worst <= 1e-6);
}

TEST_CASE("normalize and length: relative error <= 1e-6, zero stays zero") {
  std::mt19937 rng(31337);
  double worst = 0;
  for (int i = 0; i < 100000; ++i) {
    const int sh = static_cast<int>(rng() % 16);
    Vec3<Q16_16> v{Q16_16::from_raw(static_cast<int32_t>(rng()) >> (2 + sh)),
                   Q16_16::from_raw(static_cast<int32_t>(rng()) >> (2 + sh)),
                   Q16_16::from_raw(static_cast<int32_t>(rng()) >> (2 + sh))};
    const double x = v.x.raw, y = v.y.raw, z = v.z.raw, l = std::sqrt(x * x + y * y + z * z);
    if (l < 64) continue;  // tiny vectors are limited by their own quantisation, not by rsqrt
    const auto n = normalize(v);
    const double e = std::max({std::fabs(n.x.raw / 1073741824.0 - x / l), std::fabs(n.y.raw / 1073741824.0 - y / l),
                               std::fabs(n.z.raw / 1073741824.0 - z / l)});
    worst = std::max(worst, e);
    const double len = length<Q16_16>(v).raw;
    REQUIRE(std::fabs(len - l) <= 0.5 + l * 1e-6);  // one rounding plus the relative bound
  }
  WARN("normalize max component error: " << worst);
  CHECK(worst <= 1e-6);
  const auto z = normalize(Vec3<Q16_16>{Q16_16::zero(), Q16_16::zero(), Q16_16::zero()});
  CHECK((z.x.raw == 0 && z.y.raw == 0 && z.z.raw == 0));
  const auto ax = normalize(Vec3<Q16_16>{Q16_16::zero(), Q16_16::from_int(-7), Q16_16::zero()});
  CHECK(std::abs(ax.y.raw + (1 << 30)) <= 32);
}

TEST_CASE("cos_q30 from an unnormalised dot and squared length") {
  std::mt19937 rng(8);
  double worst = 0;
  for (int i = 0; i < 100000; ++i) {
    // |N| between 0.5 and 2 in Q2.30-ish formats, cosine anywhere in [-1, 1]
    const double len = 0.5 + (rng() % 100000) / 66666.0, c = ((rng() % 200001) / 100000.0) - 1.0;
    const int32_t dot_raw = static_cast<int32_t>(std::lround(len * c * (1 << 28)));
    const uint32_t len2_raw = static_cast<uint32_t>(std::llround(len * len * (1 << 28)));
    const double want = dot_raw / std::sqrt(static_cast<double>(len2_raw)) / (1 << 14);
    const double got = cos_q30(dot_raw, 28, len2_raw, 28) / 1073741824.0;
    worst = std::max(worst, std::fabs(got - want));
  }
  WARN("cos_q30 max abs error: " << worst);
  CHECK(worst <= 1e-7);
}

TEST_CASE("the one rsqrt table: every knot is the nearest integer to 2^15 sqrt(256 / (j + 64))") {
  // rsqrt_mant's seed (every second knot) and rsqrt_mant_q29's interpolation read it.
  uint32_t wrong = 0;
  for (uint32_t j = 1; j < 193; ++j) {
    const double want = std::ldexp(std::sqrt(256.0 / (j + 64)), 15);
    if (std::fabs(detail::kRsqrtKnots.v[j] - want) > 0.5) ++wrong;
  }
  CHECK(wrong == 0);
  CHECK(detail::kRsqrtKnots.v[0] == 65535);  // 2.0 does not fit: the largest Q1.15 value
}

TEST_CASE("umul_round_shr / smul_round_shr: the 16-bit-halves form equals the 64-bit expression") {
  std::mt19937_64 rng(4242);
  auto check = [](uint32_t a, uint32_t b) {
    const uint64_t p = static_cast<uint64_t>(a) * b;
    const int64_t ps = static_cast<int64_t>(static_cast<int32_t>(a)) * b;
    REQUIRE(umul_round_shr_portable<29>(a, b) == static_cast<uint32_t>((p + (1ull << 28)) >> 29));
    REQUIRE(umul_round_shr_portable<30>(a, b) == static_cast<uint32_t>((p + (1ull << 29)) >> 30));
    REQUIRE(umul_round_shr_portable<32>(a, b) == static_cast<uint32_t>((p + (1ull << 31)) >> 32));
    REQUIRE(umul_round_shr_portable<17>(a, b) == static_cast<uint32_t>((p + (1ull << 16)) >> 17));
    if (b <= 0x7FFFFFFFu)
      REQUIRE(smul_round_shr<29>(static_cast<int32_t>(a), static_cast<int32_t>(b)) ==
              static_cast<int32_t>((ps + (1ll << 28)) >> 29));
    // The signed form's Cortex-M0 branch, on the host too.
    const uint32_t r = umul_round_shr_portable<29>(a, b);
    const uint32_t rs = static_cast<int32_t>(a) < 0 ? r - (b << 3) : r;
    REQUIRE(static_cast<int32_t>(rs) == static_cast<int32_t>((ps + (1ll << 28)) >> 29));
  };
  const uint32_t edge[] = {0u, 1u, 0x7FFFu, 0x8000u, 0xFFFFu, 0x10000u, 0x1FFFFFFFu, 0x20000000u,
                           0x3FFFFFFFu, 0x40000000u, 0x7FFFFFFFu, 0x80000000u, 0xC0000000u, 0xFFFFFFFFu};
  for (uint32_t a : edge)
    for (uint32_t b : edge) check(a, b);
  for (int i = 0; i < 1000000; ++i) {
    const uint32_t a = static_cast<uint32_t>(rng()), b = static_cast<uint32_t>(rng());
    check(a, b);
    check(a >> (i % 32), b >> ((i / 32) % 32));
  }
  // Products on the rounding boundary: a b = k 2^29 + 2^28 (+/- 1) for b = 2^k.
  for (int k = 0; k < 32; ++k)
    for (uint32_t a : {0x10000000u, 0x0FFFFFFFu, 0x10000001u, 0x30000000u}) check(a >> (k % 29), 1u << k);
}
