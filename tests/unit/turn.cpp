// Unit tests for fixel/turn.hpp: Turn's Q0.32 arithmetic and sin_turn / cos_turn against double
// within the header's bound (4.71e-6), over every knot and midpoint and 10^5 random angles.
#include "fixel/turn.hpp"

#include <cmath>
#include <cstdio>
#include <random>

#include "fixel_catch.hpp"

using namespace fixel;

namespace {
constexpr double kTwoPi = 6.283185307179586476925;
constexpr double kBound = 4.71e-6;  // turn.hpp: (pi/512)^2/8 + 2 * 2^-31

double rad(Turn a) { return kTwoPi * std::ldexp(static_cast<double>(a.raw), -32); }
double val(Q2_30 v) { return std::ldexp(static_cast<double>(v.raw), -30); }

struct Worst {
  double err = 0;
  uint32_t at = 0;
  void see(Turn a) {
    const double es = std::fabs(val(sin_turn(a)) - std::sin(rad(a)));
    const double ec = std::fabs(val(cos_turn(a)) - std::cos(rad(a)));
    const double e = es > ec ? es : ec;
    if (e > err) {
      err = e;
      at = a.raw;
    }
  }
};
}  // namespace

TEST_CASE("Turn: Q0.32 of a turn, degrees and ratios round to nearest and wrap") {
  CHECK(Turn::degrees(90).raw == 1u << 30);
  CHECK(Turn::degrees(180).raw == 1u << 31);
  CHECK(Turn::degrees(-90).raw == 3u << 30);
  CHECK(Turn::degrees(450) == Turn::degrees(90));
  CHECK(Turn::ratio(1, 3).raw == 1431655765u);  // 2^32 / 3 = 1431655765.33
  CHECK(Turn::ratio(2, 3).raw == 2863311531u);  // 2863311530.67
  CHECK(Turn::ratio(-1, 4).raw == 3u << 30);
  CHECK(Turn::ratio(7, 60) == Turn::ratio(67, 60));
  CHECK((Turn::degrees(30) * 12).raw + 8u < 16u);  // 12 rounded steps of 30 degrees: ~one turn
  CHECK((Turn::ratio(1, 4) + Turn::ratio(3, 4)).raw == 0u);
  CHECK(Turn::degrees(90).half() == Turn::degrees(45));
  CHECK(Turn::degrees(-60).half().raw == Turn::degrees(300).raw / 2);  // taken in [0, 1/2) turn
  CHECK((-Turn::degrees(90)) == Turn::degrees(270));
}

TEST_CASE("sin_turn, cos_turn: exact at the quadrants, symmetric bit for bit") {
  CHECK(sin_turn(Turn{0}).raw == 0);
  CHECK(sin_turn(Turn::degrees(90)).raw == 1 << 30);
  CHECK(sin_turn(Turn::degrees(180)).raw == 0);
  CHECK(sin_turn(Turn::degrees(270)).raw == -(1 << 30));
  CHECK(cos_turn(Turn{0}).raw == 1 << 30);
  std::mt19937 rng(7);
  for (int i = 0; i < 10000; ++i) {
    const Turn a{static_cast<uint32_t>(rng())};
    INFO("raw " << a.raw);
    REQUIRE(sin_turn(-a).raw == -sin_turn(a).raw);
    REQUIRE(sin_turn(Turn::degrees(180) - a).raw == sin_turn(a).raw);
    REQUIRE(cos_turn(-a).raw == cos_turn(a).raw);
    const SinCos sc = sincos_turn(a);
    REQUIRE((sc.sin == sin_turn(a) && sc.cos == cos_turn(a)));
  }
}

TEST_CASE("sin_turn, cos_turn: |err| <= 4.71e-6 on every knot, midpoint and 10^5 random angles") {
  Worst w;
  // Knots are every 2^22 raw (1024 per turn); midpoints are where the interpolation is worst.
  for (uint32_t k = 0; k < 1024; ++k) {
    w.see(Turn{k << 22});
    w.see(Turn{(k << 22) + (1u << 21)});
    w.see(Turn{(k << 22) + (1u << 22) - 1});
  }
  std::mt19937 rng(20261219);
  for (int i = 0; i < 100000; ++i) w.see(Turn{static_cast<uint32_t>(rng())});
  std::printf("sin_turn/cos_turn: max |err| %.3g (bound %.3g = 2^%.2f) at raw %u\n", w.err, kBound,
              std::log2(w.err), w.at);
  CHECK(w.err <= kBound);
  CHECK(w.err > kBound / 2);  // the midpoint error is near the proven bound: the sweep reached it
}

TEST_CASE("sin_turn: small angles within 1e-5 relative + 2e-9 (the lerp error scales with sin)") {
  double worst_rel = 0;
  for (uint32_t raw = 1u << 10; raw < (1u << 28); raw += raw / 97 + 1) {
    const double s = std::sin(rad(Turn{raw}));
    const double e = std::fabs(val(sin_turn(Turn{raw})) - s);
    INFO("raw " << raw);
    REQUIRE(e <= 1e-5 * s + 2e-9);
    if (s > 1e-3 && e / s > worst_rel) worst_rel = e / s;
  }
  std::printf("sin_turn below 1/16 turn: max relative error %.3g (sin > 1e-3)\n", worst_rel);
}
