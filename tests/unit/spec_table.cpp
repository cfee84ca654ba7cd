// Unit tests for fixel/spec_table.hpp: compile-time and run-time tables are the same bytes,
// lookup edges, monotonicity, the integer log/exp under the builder.
#include "fixel/spec_table.hpp"

#include <cmath>
#include <cstring>

#include "fixel_catch.hpp"

using namespace fixel;

namespace {
// Built by the compiler (this is what firmware puts in flash).
constexpr SpecTable kT1 = make_spec_table(1u << 16);
constexpr SpecTable kT1_5 = make_spec_table(3u << 15);
constexpr SpecTable kT32 = make_spec_table(32u << 16);
constexpr SpecTable kT2000 = make_spec_table(2000u << 16);
static_assert(kT32.v[0] == 65535, "x = 1 gives 1.0");
static_assert(sizeof(SpecTable) <= 1024, "at most 1 KiB per table");

SpecTable runtime(uint32_t n_q16) {
  volatile uint32_t n = n_q16;  // keep the compiler from folding it
  SpecTable t{};
  build_spec_table(n, t);
  return t;
}
}  // namespace

TEST_CASE("constexpr and run-time tables are byte-identical") {
  const std::pair<const SpecTable*, uint32_t> cases[] = {
      {&kT1, 1u << 16}, {&kT1_5, 3u << 15}, {&kT32, 32u << 16}, {&kT2000, 2000u << 16}};
  for (const auto& c : cases) {
    const SpecTable r = runtime(c.second);
    CHECK(std::memcmp(c.first, &r, sizeof(SpecTable)) == 0);
  }
  WARN("SpecTable size: " << sizeof(SpecTable) << " bytes");
}

TEST_CASE("lookup edges: x >= 1, x <= 0, monotonic in u") {
  for (uint32_t n : {1u, 7u, 128u, 2000u}) {
    const SpecTable t = runtime(n << 16);
    CHECK(t.lookup(0) == 65535);
    CHECK(t.lookup(-12345) == 65535);       // x slightly above 1 (a rounding overshoot)
    CHECK(t.lookup(1 << 30) == 0);          // x = 0
    CHECK(t.lookup(INT32_MAX) == 0);        // x = -1
    uint32_t prev = 65535;
    for (int32_t u = 0; u <= (1 << 30); u += 997) {
      const uint32_t v = t.lookup(u);
      REQUIRE(v <= prev);
      prev = v;
    }
  }
}

TEST_CASE("exponent is clamped to [1, 2000]") {
  CHECK(runtime(0).n_q16 == SpecTable::kMinExponentQ16);
  CHECK(runtime(5000u << 16).n_q16 == SpecTable::kMaxExponentQ16);
}

TEST_CASE("lookup follows pow at a few hand-picked points") {
  const SpecTable t = runtime(10u << 16);
  // 0.9^10 = 0.3486784401
  const int32_t u = static_cast<int32_t>(std::llround(0.1 * 1073741824.0));
  CHECK(std::fabs(t.lookup(u) / 65536.0 - 0.3486784401) < 0.1 / 255);
  const SpecTable t2 = runtime(2000u << 16);
  // (1 - 1e-3)^2000 = e^(2000 ln 0.999) = 0.1351999
  const int32_t u2 = static_cast<int32_t>(std::llround(1e-3 * 1073741824.0));
  CHECK(std::fabs(t2.lookup(u2) / 65536.0 - std::pow(0.999, 2000.0)) < 0.1 / 255);
}

TEST_CASE("integer ln and exp under the builder") {
  using namespace spec_detail;
  const double one = 72057594037927936.0;  // 2^56
  CHECK(std::fabs(kLn2 / one - std::log(2.0)) < 1e-15);
  for (double y : {1.0, 0.999999, 0.9, 0.75, 0.5, 0.3, 1e-3, 1e-9}) {
    const int64_t y56 = static_cast<int64_t>(y * one);
    CHECK(std::fabs(ln56(y56) / one - std::log(y56 / one)) < 1e-13);
  }
  for (double a : {0.0, 1e-9, 0.3, 0.69, 1.0, 5.0, 9.5, 30.0}) {
    const int64_t a56 = static_cast<int64_t>(a * one);
    CHECK(std::fabs(exp_neg56(a56) / one - std::exp(-a56 / one)) < 1e-14);
  }
  CHECK(exp_neg56(50 * kOne) == 0);
  CHECK(std::fabs(pow56(static_cast<int64_t>(0.5 * one), 3u << 16) / one - 0.125) < 1e-14);
}

TEST_CASE("spec_pow_q16 (the slow exact path) matches pow") {
  for (double n : {1.0, 2.5, 100.0, 2000.0})
    for (double x : {0.0, 0.2, 0.9, 0.99, 0.9999, 1.0}) {
      const int32_t u = static_cast<int32_t>(std::llround((1 - x) * 1073741824.0));
      const double got = spec_pow_q16(u, static_cast<uint32_t>(n * 65536)) / 65536.0;
      CHECK(std::fabs(got - std::pow(x, n)) <= 1.0 / 65536);
    }
}
