// Span-loop primitives: the specialised rsqrt equals rsqrt_q bit for bit, spans and depth of
// an active triangle, and to_8bit rounding.
#include <algorithm>
#include <random>

#include "fixel/raster_span.hpp"
#include "fixel_catch.hpp"

using namespace fixel;

TEST_CASE("rsqrt_q60 is rsqrt_q(x, 60) bit for bit") {
  std::mt19937_64 rng(2024);
  int checked = 0;
  for (int i = 0; i < 200000; ++i) {
    // Random magnitudes over the whole 63-bit range, biased to the span loop's 2^58..2^62.
    const int bits = i % 3 == 0 ? static_cast<int>(rng() % 63) + 1 : 58 + static_cast<int>(rng() % 4);
    const uint64_t x = (rng() >> (64 - bits)) | (uint64_t{1} << (bits - 1));
    const ScaleFactor a = rsqrt_q60(x), b = rsqrt_q(x, 60);
    REQUIRE(a.mant == b.mant);
    REQUIRE(a.exp == b.exp);
    ++checked;
  }
  CHECK(rsqrt_q60(0).mant == 0);
  CHECK(checked == 200000);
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
