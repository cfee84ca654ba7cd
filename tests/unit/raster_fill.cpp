// The fill rule: random tilings, fans, grids and slivers cover every pixel exactly once;
// the active-list spans equal the reference row_span on every row; a closed mesh has no
// pinholes.
#include <random>
#include <vector>

#include "fixel/raster_active.hpp"
#include "fixel/raster_span.hpp"
#include "fixel_catch.hpp"
#include "raster_support.hpp"

using namespace fixel;

namespace {

struct P {
  int32_t x, y;  // Q.4
};

ScreenTriangle tri(P a, P b, P c) {
  ScreenTriangle t;
  t.v[0] = {a.x, a.y, 1u << 20};
  t.v[1] = {b.x, b.y, 1u << 20};
  t.v[2] = {c.x, c.y, 1u << 20};
  if (signed_area2(t.v[0], t.v[1], t.v[2]) < 0) std::swap(t.v[1], t.v[2]);
  return t;
}

// Coverage counts of a set of triangles over a w x h frame, through row_span; and the same
// through the active-list path (setup_active + advance_active + active_span), which must
// agree span by span.
std::vector<int> coverage(const std::vector<ScreenTriangle>& tris, int w, int h, bool* agree) {
  std::vector<int> count(static_cast<size_t>(w * h), 0);
  *agree = true;
  for (const ScreenTriangle& t : tris) {
    if (signed_area2(t.v[0], t.v[1], t.v[2]) == 0) continue;
    int32_t y0 = 0, y1 = 0;
    row_range(t, &y0, &y1);
    if (y0 < 0) y0 = 0;
    if (y1 > h) y1 = h;
    if (y0 >= y1) continue;
    const TriangleEdges e = make_edges(t);
    ActiveTriangle a{};
    setup_active(a, t, y0);
    for (int32_t y = y0; y < y1; ++y) {
      int32_t x0 = 0, x1 = 0, ax0 = 0, ax1 = 0;
      const bool any = row_span(e, y, 0, w, &x0, &x1);
      const bool aany = active_span(a, 0, w, &ax0, &ax1);
      if (any != aany || (any && (x0 != ax0 || x1 != ax1))) *agree = false;
      if (any)
        for (int32_t x = x0; x < x1; ++x) ++count[static_cast<size_t>(y * w + x)];
      advance_active(a);
    }
  }
  return count;
}

// Random triangulation of the rectangle [0, w] x [0, h] (Q.4 corners) by repeated 1 -> 3
// splits at random interior points: a valid tiling full of slivers and odd edge slopes.
std::vector<ScreenTriangle> random_tiling(int w, int h, int splits, std::mt19937& rng) {
  const P c0{0, 0}, c1{w * 16, 0}, c2{w * 16, h * 16}, c3{0, h * 16};
  std::vector<std::array<P, 3>> t = {{c0, c1, c2}, {c0, c2, c3}};
  for (int i = 0; i < splits; ++i) {
    std::uniform_int_distribution<size_t> pick(0, t.size() - 1);
    const size_t k = pick(rng);
    const auto [a, b, c] = t[k];
    // A random point as integer barycentrics (exactly inside or on an edge: a tiling either way).
    std::uniform_int_distribution<int> u(0, 1000);
    const int64_t wa = u(rng), wb = u(rng), wc = u(rng) + 1, s = wa + wb + wc;
    const P p{static_cast<int32_t>((wa * a.x + wb * b.x + wc * c.x) / s),
              static_cast<int32_t>((wa * a.y + wb * b.y + wc * c.y) / s)};
    // Keep only points strictly inside (the rounding above may leave the triangle).
    const ScreenTriangle o = tri(a, b, c);
    const TriangleEdges e = make_edges(o);
    bool inside = true;
    for (const EdgeFn& f : e.e) inside = inside && f.at(p.x, p.y) > 0;
    if (!inside) continue;
    t[k] = {a, b, p};
    t.push_back({b, c, p});
    t.push_back({c, a, p});
  }
  std::vector<ScreenTriangle> out;
  for (const auto& q : t) out.push_back(tri(q[0], q[1], q[2]));
  return out;
}

int count_not_once(const std::vector<int>& c) {
  int bad = 0;
  for (int v : c) bad += v != 1;
  return bad;
}

}  // namespace

TEST_CASE("random tilings of a rectangle cover every pixel exactly once") {
  std::mt19937 rng(12345);
  for (int round = 0; round < 8; ++round) {
    const int w = 23 + round * 5, h = 17 + round * 3;
    const auto tris = random_tiling(w, h, 60 + 40 * round, rng);
    bool agree = false;
    const auto c = coverage(tris, w, h, &agree);
    INFO("round " << round << " triangles " << tris.size());
    CHECK(agree);
    CHECK(count_not_once(c) == 0);
  }
}

TEST_CASE("grids with vertices on pixel centres and edges through them cover exactly once") {
  // Vertices exactly on sample points and edges through sample points: every tie case.
  const int w = 32, h = 24;
  std::mt19937 rng(7);
  for (int step : {8, 16, 24, 40}) {
    std::vector<ScreenTriangle> tris;
    for (int y = 0; y < h * 16; y += step)
      for (int x = 0; x < w * 16; x += step) {
        const int x1 = std::min(x + step, w * 16), y1 = std::min(y + step, h * 16);
        const P a{x, y}, b{x1, y}, c{x1, y1}, d{x, y1};
        if (rng() & 1) {
          tris.push_back(tri(a, b, c));
          tris.push_back(tri(a, c, d));
        } else {
          tris.push_back(tri(a, b, d));
          tris.push_back(tri(b, c, d));
        }
      }
    bool agree = false;
    const auto c = coverage(tris, w, h, &agree);
    INFO("step " << step);
    CHECK(agree);
    CHECK(count_not_once(c) == 0);
  }
}

TEST_CASE("fans around a point and slivers cover exactly once") {
  const int w = 40, h = 30;
  std::mt19937 rng(99);
  for (int round = 0; round < 6; ++round) {
    // Fan from an interior centre to points along the whole boundary of the rectangle.
    std::uniform_int_distribution<int> ux(1, w * 16 - 1), uy(1, h * 16 - 1);
    const P centre{ux(rng), uy(rng)};
    std::vector<P> ring;
    const int n = 7 + round * 9;
    for (int i = 0; i < n; ++i) ring.push_back({i * w * 16 / n, 0});
    for (int i = 0; i < n; ++i) ring.push_back({w * 16, i * h * 16 / n});
    for (int i = 0; i < n; ++i) ring.push_back({w * 16 - i * w * 16 / n, h * 16});
    for (int i = 0; i < n; ++i) ring.push_back({0, h * 16 - i * h * 16 / n});
    std::vector<ScreenTriangle> tris;
    for (size_t i = 0; i < ring.size(); ++i) tris.push_back(tri(centre, ring[i], ring[(i + 1) % ring.size()]));
    bool agree = false;
    const auto c = coverage(tris, w, h, &agree);
    CHECK(agree);
    CHECK(count_not_once(c) == 0);
  }
  // Slivers: a long thin strip of triangles one sub-pixel wide, side by side, tile a band.
  std::vector<ScreenTriangle> tris;
  for (int i = 0; i < 40 * 16; i += 3) {
    const int i1 = std::min(i + 3, 40 * 16);
    tris.push_back(tri({i, 0}, {i1, 0}, {i1 + 7, 30 * 16}));
    tris.push_back(tri({i, 0}, {i1 + 7, 30 * 16}, {i + 7, 30 * 16}));
  }
  tris.push_back(tri({0, 0}, {7, 30 * 16}, {0, 30 * 16}));
  bool agree = false;
  const auto c = coverage(tris, 40, 30, &agree);
  CHECK(agree);
  CHECK(count_not_once(c) == 0);
}

TEST_CASE("pixel centres: a 1x1 square covers exactly its pixel, a degenerate triangle none") {
  // Square [16, 32] x [16, 32] in Q.4 = pixel (1, 1) only.
  std::vector<ScreenTriangle> sq = {tri({16, 16}, {32, 16}, {32, 32}), tri({16, 16}, {32, 32}, {16, 32})};
  bool agree = false;
  const auto c = coverage(sq, 4, 4, &agree);
  CHECK(agree);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) CHECK(c[static_cast<size_t>(y * 4 + x)] == ((x == 1 && y == 1) ? 1 : 0));
  // A triangle with its top edge exactly on row 1's sample line covers row 1 (top edge
  // inclusive); one with its bottom edge there does not (bottom exclusive).
  const ScreenTriangle top = tri({0, 24}, {64, 24}, {32, 56});
  const ScreenTriangle bottom = tri({0, 24}, {32, -8}, {64, 24});
  int32_t x0 = 0, x1 = 0;
  CHECK(row_span(make_edges(top), 1, 0, 4, &x0, &x1));
  CHECK_FALSE(row_span(make_edges(bottom), 1, 0, 4, &x0, &x1));
  const ScreenTriangle flat = tri({0, 0}, {30, 30}, {60, 60});
  CHECK(signed_area2(flat.v[0], flat.v[1], flat.v[2]) == 0);
}

TEST_CASE("a closed mesh has no pinholes") {
  // Culling on (front layer only) and off (front and back layers) must cover the same
  // pixels, and each row of the sphere's silhouette is one contiguous run.
  for (Shading mode : {Shading::flat, Shading::phong}) {
    rtest::S1 s1(mode, 96);
    RenderTarget t;
    t.width = 96;
    t.height = 96;
    t.format = PixelFormat::rgb888;
    s1.scene.background = {1, 2, 3};
    RendererLimits lim;
    lim.max_active = 200;
    const rtest::Frame on = rtest::render(s1.scene, t, lim);
    s1.obj.cull_backfaces = false;
    const rtest::Frame off = rtest::render(s1.scene, t, lim);
    CHECK(on.stats.capacity_dropped == 0);
    CHECK(off.stats.capacity_dropped == 0);
    REQUIRE(on.ok);
    REQUIRE(off.ok);
    CHECK(on.stats.pixels_covered == off.stats.pixels_covered);
    CHECK(on.stats.triangles_culled > 0);
    CHECK(off.stats.triangles_drawn > on.stats.triangles_drawn);
    int gaps = 0;
    for (int y = 0; y < 96; ++y) {
      int runs = 0;
      bool prev = false;
      for (int x = 0; x < 96; ++x) {
        const uint8_t* p = on.pixels.data() + (y * 96 + x) * 3;
        const bool bg = p[0] == 1 && p[1] == 2 && p[2] == 3;
        const bool bg_off = off.pixels[static_cast<size_t>((y * 96 + x) * 3)] == 1;
        if (bg != bg_off) ++gaps;
        if (!bg && !prev) ++runs;
        prev = !bg;
      }
      CHECK(runs <= 1);
    }
    CHECK(gaps == 0);
  }
}
