// The reference rasterizer's fill rule: shared edges give each pixel to exactly
// one triangle, top-left rule on exact centres, and perspective weights sum to 1.
#include <random>

#include "fixel_catch.hpp"
#include "reference/raster_ref.hpp"

using namespace fixel::ref;

namespace {
ScreenVertex sv(std::int64_t x, std::int64_t y) {
  return {x, y, 1.0};
}
}  // namespace

TEST_CASE("a jittered grid of triangles covers every pixel exactly once") {
  std::mt19937 rng(12345);
  const int W = 40, H = 30, n = 8;  // (n+1)^2 grid points spanning beyond the frame
  std::uniform_int_distribution<int> jit(-40, 40);
  std::vector<ScreenVertex> g;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool border = i == 0 || j == 0 || i == n || j == n;
      const std::int64_t x = -32 + i * (W * 16 + 64) / n + (border ? 0 : jit(rng));
      const std::int64_t y = -32 + j * (H * 16 + 64) / n + (border ? 0 : jit(rng));
      g.push_back(sv(x, y));
    }
  std::vector<ScreenTriangle> tris;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto a = g[static_cast<size_t>(j * (n + 1) + i)],
                 b = g[static_cast<size_t>(j * (n + 1) + i + 1)];
      const auto c = g[static_cast<size_t>((j + 1) * (n + 1) + i)],
                 d = g[static_cast<size_t>((j + 1) * (n + 1) + i + 1)];
      tris.push_back({{a, b, d}, 0});
      tris.push_back({{a, d, c}, 0});
    }
  // Rasterise each triangle alone and count hits per pixel.
  std::vector<int> hits(static_cast<size_t>(W * H), 0);
  for (const auto& t : tris) {
    const auto f = rasterize({t}, W, H, 4);
    for (size_t i = 0; i < f.size(); ++i) hits[i] += f[i].tri >= 0;
  }
  for (int h : hits) REQUIRE(h == 1);
}

TEST_CASE("top-left rule on exact pixel centres") {
  // Square [0, 2] x [0, 2] pixels split on its diagonal; centres at 8 and 24 (Q.4).
  // Edges through centres: x = 8 would be a left edge. Use a square whose edges
  // pass exactly through the centres of column 0 and row 0, and of column 2 / row 2.
  const auto a = sv(8, 8), b = sv(40, 8), c = sv(40, 40), d = sv(8, 40);
  std::vector<int> hits(25, 0);
  for (const ScreenTriangle& t : {ScreenTriangle{{a, b, c}, 0}, ScreenTriangle{{a, c, d}, 0}}) {
    const auto f = rasterize({t}, 5, 5, 4);
    for (size_t i = 0; i < f.size(); ++i) hits[i] += f[i].tri >= 0;
  }
  // Top (y = 0) and left (x = 0) boundaries are included, bottom and right excluded.
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x)
      CHECK(hits[static_cast<size_t>(y * 5 + x)] == ((x < 2 && y < 2) ? 1 : 0));
}

TEST_CASE("nearer triangle wins; exact ties keep the first; weights sum to 1") {
  ScreenTriangle near_t{{sv(0, 0), sv(160, 0), sv(0, 160)}, 0}, far_t = near_t;
  for (auto& v : near_t.v) v.inv_w = 0.5;  // w = 2
  for (auto& v : far_t.v) v.inv_w = 0.25;  // w = 4
  auto f = rasterize({far_t, near_t}, 4, 4, 4);
  CHECK(f[0].tri == 1);
  f = rasterize({near_t, near_t}, 4, 4, 4);
  CHECK(f[0].tri == 0);
  ScreenTriangle p{{sv(0, 0), sv(160, 0), sv(0, 160)}, 0};
  p.v[0].inv_w = 1, p.v[1].inv_w = 0.1, p.v[2].inv_w = 0.5;
  f = rasterize({p}, 8, 8, 4);
  for (const auto& fr : f)
    if (fr.tri >= 0) CHECK(fr.weight[0] + fr.weight[1] + fr.weight[2] == Approx(1.0));
}

TEST_CASE("signed area: front faces (CCW in y-up NDC) are negative with y down") {
  // On screen (y down): (0,0) -> (0,16) -> (16,0) runs counter-clockwise as seen.
  CHECK(signed_area2({{sv(0, 0), sv(0, 16), sv(16, 0)}, 0}) < 0);
  CHECK(signed_area2({{sv(0, 0), sv(16, 0), sv(0, 16)}, 0}) > 0);
}
