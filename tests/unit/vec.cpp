// Unit tests for fixel/vec.hpp: exact dot and cross products, saturation.
#include "fixel/vec.hpp"

#include <cmath>
#include <random>

#include "fixel_catch.hpp"

using namespace fixel;

namespace {
Vec3<Q16_16> v16(double x, double y, double z) {
  auto c = [](double d) { return Q16_16::from_raw(static_cast<int32_t>(std::lround(d * 65536))); };
  return {c(x), c(y), c(z)};
}
double d16(Q16_16 q) { return q.raw / 65536.0; }
}  // namespace

TEST_CASE("dot product is exact before its single rounding") {
  std::mt19937 rng(11);
  for (int i = 0; i < 50000; ++i) {
    Vec3<Q2_30> a{Q2_30::from_raw(static_cast<int32_t>(rng()) >> 2), Q2_30::from_raw(static_cast<int32_t>(rng()) >> 2),
                  Q2_30::from_raw(static_cast<int32_t>(rng()) >> 2)};
    Vec3<Q2_30> b{Q2_30::from_raw(static_cast<int32_t>(rng()) >> 2), Q2_30::from_raw(static_cast<int32_t>(rng()) >> 2),
                  Q2_30::from_raw(static_cast<int32_t>(rng()) >> 2)};
    const __int128 exact = (__int128)a.x.raw * b.x.raw + (__int128)a.y.raw * b.y.raw + (__int128)a.z.raw * b.z.raw;
    REQUIRE(dot_wide(a, b) == static_cast<int64_t>(exact));
    REQUIRE(dot<Q2_30>(a, b).raw == static_cast<int32_t>((exact + (1 << 29)) >> 30));
  }
}

TEST_CASE("dot saturates instead of wrapping") {
  const Vec3<Q16_16> big{Q16_16::max(), Q16_16::max(), Q16_16::max()};
  CHECK(dot<Q16_16>(big, big).raw == INT32_MAX);
  CHECK(dot<Q16_16>(big, -big).raw == INT32_MIN);
  CHECK(length2<Q16_16>(v16(3, 4, 12)).raw == 169 * 65536);
}

TEST_CASE("cross product of axes and a random check") {
  const Vec3<Q2_30> x{Q2_30::from_int(1), Q2_30::zero(), Q2_30::zero()};
  const Vec3<Q2_30> y{Q2_30::zero(), Q2_30::from_int(1), Q2_30::zero()};
  const Vec3<Q2_30> z = cross<Q2_30>(x, y);
  CHECK(z.x.raw == 0);
  CHECK(z.y.raw == 0);
  CHECK(z.z.raw == (1 << 30));
  const auto c = cross<Q16_16>(v16(1.5, -2, 0.25), v16(-3, 0.5, 4));
  CHECK(d16(c.x) == Approx(-2 * 4 - 0.25 * 0.5));
  CHECK(d16(c.y) == Approx(0.25 * -3 - 1.5 * 4));
  CHECK(d16(c.z) == Approx(1.5 * 0.5 - (-2) * (-3)));
}
