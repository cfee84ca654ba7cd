// Span-loop primitives: the Phong loop's rsqrt and cosine against exact values, spans and
// depth of an active triangle, and to_8bit rounding.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "fixel/raster_span.hpp"
#include "fixel_catch.hpp"
#include "raster_support.hpp"

using namespace fixel;

TEST_CASE("span_rsqrt_mant: 2^29 / sqrt(u / 2^32) within 2.5e-9") {
  std::mt19937_64 rng(2024);
  std::vector<uint32_t> us = {1u << 30, (1u << 30) + 1, 0xFFFFFFFFu, 0xFFFFFF00u};
  for (uint32_t j = 64; j < 256; ++j) {  // both sides of every knot
    us.push_back(j << 24);
    us.push_back((j << 24) - 1);
    us.push_back((j << 24) + (1u << 23));
  }
  for (int i = 0; i < 400000; ++i)
    us.push_back((1u << 30) + static_cast<uint32_t>(rng() % (3ull << 30)));
  double worst = 0;
  for (const uint32_t u : us) {
    if (u < (1u << 30)) continue;
    const uint32_t y = span_rsqrt_mant(u);
    const long double exact = std::ldexp(1.0L, 45) / std::sqrt(static_cast<long double>(u));
    const double rel = static_cast<double>(y / exact - 1);
    worst = std::max(worst, std::fabs(rel));
    REQUIRE(std::fabs(rel) < 2.5e-9);
    REQUIRE(y <= (1u << 30));  // fits the signed multiply of the cosines
  }
  INFO("worst relative error " << worst);
  CHECK(worst > 1e-10);  // the check above saw real values
}

TEST_CASE("span_cos_q30: dot / |u| from the forward-differenced Q60 values") {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> un(-1.0, 1.0);
  auto unit_q30 = [&](int32_t out[3]) {
    double v[3], l2 = 0;
    do {
      l2 = 0;
      for (double& c : v) {
        c = un(rng);
        l2 += c * c;
      }
    } while (l2 < 0.01 || l2 > 1);
    for (int k = 0; k < 3; ++k)
      out[k] = static_cast<int32_t>(std::lround(v[k] / std::sqrt(l2) * 1073741824.0));
  };
  int64_t worst = 0;
  for (int i = 0; i < 200000; ++i) {
    int32_t l[3], u[3];
    unit_q30(l);
    // Normals of every scale the planes give, components < 2^29.
    const int bits = 8 + static_cast<int>(rng() % 22);  // |u| up to 2^29
    for (int32_t& c : u)
      c = static_cast<int32_t>(static_cast<int64_t>(rng() % (2ull << bits)) - (1ll << bits));
    int64_t dot = 0, len2 = 0;
    for (int k = 0; k < 3; ++k) {
      dot += int64_t{u[k]} * l[k];
      len2 += int64_t{u[k]} * u[k];
    }
    if (len2 < 4) continue;
    const long double exact =
        static_cast<long double>(dot) / std::sqrt(static_cast<long double>(len2));
    const int64_t err =
        std::llabs(span_cos_q30(dot, len2) - static_cast<int64_t>(std::llround(exact)));
    worst = std::max(worst, err);
    REQUIRE(err <= 6);  // ulp of Q2.30: 2 from the dot's 30 bits, 2 from the rsqrt, rounding
  }
  INFO("worst error " << worst << " ulp");
  CHECK(worst >= 1);
  // No direction: |u|^2 below 4, from 2^60 on, or negative (a degenerate entry's modular sums).
  CHECK(span_cos_q30(1ll << 40, 3) == 0);
  CHECK(span_cos_q30(1ll << 59, 1ll << 60) == 0);
  CHECK(span_cos_q30(1ll << 40, -(1ll << 50)) == 0);
  CHECK(std::abs(span_cos_q30(1ll << 59, (1ll << 60) - 1) - (1 << 29)) <= 2);  // inside: 0.5
  CHECK(std::abs(span_cos_q30(-(1ll << 31), 4) + (1 << 30)) <= 2);  // the shortest: cos -1
}

TEST_CASE("to_8bit rounds UQ1.15 to 8 bits") {
  CHECK(to_8bit(0) == 0);
  CHECK(to_8bit(32768) == 255);
  CHECK(to_8bit(40000) == 255);  // clamped
  // 0.5 * 255 = 127.5 -> 128 (half up).
  CHECK(to_8bit(16384) == 128);
  for (uint32_t c = 0; c <= 32768; c += 7) {
    const double exact = c * 255.0 / 32768.0;
    CHECK(std::abs(to_8bit(c) - exact) <= 0.5 + 1e-9);
  }
}

TEST_CASE("active spans and depth of a triangle") {
  // Triangle (2,1) (10,1) (2,9) in pixels (oriented: area2 > 0), depth 2^27 everywhere.
  ScreenTriangle t;
  t.v[0] = {2 * 16, 1 * 16, 1u << 27};
  t.v[1] = {10 * 16, 1 * 16, 1u << 27};
  t.v[2] = {2 * 16, 9 * 16, 1u << 27};
  REQUIRE(signed_area2(t.v[0], t.v[1], t.v[2]) > 0);
  ActiveTriangle a{};
  setup_active(a, t, 0);
  CHECK(a.y_end == 9);
  int32_t x0 = 0, x1 = 0;
  CHECK_FALSE(active_span(a, 0, 64, &x0, &x1));  // row 0 (centre 0.5) is above the top edge
  advance_active(a);                              // row 1: centre y = 1.5
  REQUIRE(active_span(a, 0, 64, &x0, &x1));
  // Centres x + 0.5 in [2, 10 - 0.5) : x = 2..8 (the hypotenuse x + y = 11 is a right edge).
  CHECK(x0 == 2);
  CHECK(x1 == 9);
  CHECK(depth_at(a, 5) == (1 << 27));
  CHECK(depth_step(a) == 0);
  // Clipped to the caller's window.
  REQUIRE(active_span(a, 4, 6, &x0, &x1));
  CHECK(x0 == 4);
  CHECK(x1 == 6);
}

TEST_CASE("edge walks give row_span's exact spans and edge values on every row") {
  std::mt19937 rng(77);
  int rows_checked = 0;
  for (int t = 0; t < 4000; ++t) {
    // Mostly small triangles near the screen, some long slivers and far-off vertices, and
    // vertices snapped to pixel centres or edges so that the top-left ties are exercised.
    const int range = t % 7 == 0 ? 30000 : (t % 3 == 0 ? 4000 : 400);
    auto coord = [&](int centre) {
      int v = centre + static_cast<int>(rng() % (2u * static_cast<unsigned>(range) + 1)) - range;
      if (t % 5 == 0) v = (v / 8) * 8;
      return std::clamp(v, -32000, 32000);
    };
    ScreenTriangle s;
    for (auto& v : s.v) v = {coord(1600), coord(1600), 1u << 27};
    if (t % 11 == 0) s.v[1].y_q4 = s.v[0].y_q4;  // a horizontal edge
    int64_t area = signed_area2(s.v[0], s.v[1], s.v[2]);
    if (area == 0) continue;
    if (area < 0) std::swap(s.v[1], s.v[2]);
    const TriangleEdges e = make_edges(s);
    int32_t y0 = 0, y1 = 0;
    row_range(s, &y0, &y1);
    const int32_t first = std::max(y0, -40), last = std::min(y1, first + 300);
    ActiveTriangle a{};
    int vw[3];
    setup_active(a, s, first, vw);
    for (int32_t y = first; y < last; ++y) {
      int32_t xb = 0, xe = 0, lo = 0, hi = 0;
      const bool want = row_span(e, y, -100000, 100000, &xb, &xe);
      const bool got = active_span(a, -100000, 100000, &lo, &hi);
      REQUIRE(want == got);
      if (want) {
        REQUIRE(lo == xb);
        REQUIRE(hi == xe);
        // Edge values at the span's ends equal the edge functions (walk order permutes them).
        for (int32_t x : {lo, hi - 1}) {
          int64_t ev[3];
          edge_values(a, x, ev);
          for (int i = 0; i < 3; ++i)
            REQUIRE(ev[i] == e.e[vw[i]].at(pixel_centre_q4(x), pixel_centre_q4(y)));
        }
      }
      ++rows_checked;
      advance_active(a);
    }
  }
  CHECK(rows_checked > 100000);
}

TEST_CASE("Phong with one light: the specialised loop gives the general loop's frame") {
  // The one-light loop skips the rsqrt where N.L <= 0 and N.V where N.L cannot reach the
  // specular cut-off; a second light of zero intensity sends the same frame through the
  // general loop, which adds nothing for it. Lights toward the viewer (L.V near 1: most
  // pixels skip), across it, from behind, and the S1 light; both models, two writers.
  const rtest::LookAt la = rtest::look_at({0, 0, 3}, {0, 0, 0}, {0, 1, 0});
  int compared = 0;
  for (const bool blinn : {false, true}) {
    for (const rtest::V3 dir :
         {rtest::V3{1, 1, 1}, rtest::V3{0, 0, 1}, rtest::V3{1, 0, 0.1}, rtest::V3{-1, 0.3, -0.5}}) {
      for (const PixelFormat fmt : {PixelFormat::rgb565_be, PixelFormat::rgb888}) {
        rtest::S1 one(Shading::phong, 120);
        one.mat->m.model = blinn ? SpecularModel::blinn : SpecularModel::phong;
        one.scene.lighting =
            rtest::lighting(rtest::rgb(0.1, 0.1, 0.1), {rtest::directional(la, dir)});
        rtest::S1 two(Shading::phong, 120);
        two.mat->m.model = one.mat->m.model;
        two.scene.lighting =
            rtest::lighting(rtest::rgb(0.1, 0.1, 0.1),
                            {rtest::directional(la, dir), rtest::directional(la, {0, 1, 0}, 0.0)});
        RenderTarget t;
        t.width = 120;
        t.height = 120;
        t.format = fmt;
        const rtest::Frame a = rtest::render(one.scene, t), b = rtest::render(two.scene, t);
        REQUIRE(a.ok);
        REQUIRE(b.ok);
        REQUIRE(a.stats.pixels_covered > 2000u);
        CHECK(a.pixels == b.pixels);
        ++compared;
      }
    }
  }
  CHECK(compared == 16);
}
