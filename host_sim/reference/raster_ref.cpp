#include "reference/raster_ref.hpp"

#include <algorithm>
#include <limits>

namespace fixel::ref {
namespace {

// E(P) = (B - A) x (P - A) with y down; > 0 on the inside of a clockwise edge.
std::int64_t edge(const ScreenVertex& a, const ScreenVertex& b, std::int64_t px, std::int64_t py) {
  return (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
}

// Top-left rule for a triangle with positive signed_area2: an edge going right
// along a row (dy == 0, dx > 0) is a top edge; an edge going up (dy < 0) is a
// left edge. Samples exactly on other edges belong to the neighbour.
bool top_left(const ScreenVertex& a, const ScreenVertex& b) {
  const std::int64_t dx = b.x - a.x, dy = b.y - a.y;
  return (dy == 0 && dx > 0) || dy < 0;
}

}  // namespace

std::int64_t signed_area2(const ScreenTriangle& t) {
  return edge(t.v[0], t.v[1], t.v[2].x, t.v[2].y);
}

std::vector<Fragment> rasterize(const std::vector<ScreenTriangle>& tris, int width, int height,
                                int sub) {
  const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height);
  std::vector<Fragment> frags(n);
  std::vector<double> depth(n, std::numeric_limits<double>::infinity());
  const std::int64_t one = std::int64_t{1} << sub, half = one >> 1;
  for (size_t ti = 0; ti < tris.size(); ++ti) {
    ScreenTriangle t = tris[ti];
    std::array<int, 3> order{0, 1, 2};  // input vertex index of each oriented slot
    std::int64_t area = signed_area2(t);
    if (area == 0) continue;
    if (area < 0) {
      std::swap(t.v[1], t.v[2]);
      std::swap(order[1], order[2]);
      area = -area;
    }
    const auto& a = t.v[0];
    const auto& b = t.v[1];
    const auto& c = t.v[2];
    // Pixel rows/columns whose centres can lie inside the bounding box.
    auto first = [&](std::int64_t lo) {
      return (lo - half + one - 1) >> sub;
    };                                                                // ceil((lo - half) / one)
    auto last = [&](std::int64_t hi) { return (hi - half) >> sub; };  // floor
    const std::int64_t x0 = std::max<std::int64_t>(0, first(std::min({a.x, b.x, c.x})));
    const std::int64_t x1 = std::min<std::int64_t>(width - 1, last(std::max({a.x, b.x, c.x})));
    const std::int64_t y0 = std::max<std::int64_t>(0, first(std::min({a.y, b.y, c.y})));
    const std::int64_t y1 = std::min<std::int64_t>(height - 1, last(std::max({a.y, b.y, c.y})));
    const bool tl0 = top_left(b, c), tl1 = top_left(c, a), tl2 = top_left(a, b);
    for (std::int64_t y = y0; y <= y1; ++y) {
      const std::int64_t py = (y << sub) + half;
      for (std::int64_t x = x0; x <= x1; ++x) {
        const std::int64_t px = (x << sub) + half;
        const std::int64_t e0 = edge(b, c, px, py), e1 = edge(c, a, px, py),
                           e2 = edge(a, b, px, py);
        if (e0 < 0 || e1 < 0 || e2 < 0) continue;
        if ((e0 == 0 && !tl0) || (e1 == 0 && !tl1) || (e2 == 0 && !tl2)) continue;
        const double l[3] = {static_cast<double>(e0) / static_cast<double>(area),
                             static_cast<double>(e1) / static_cast<double>(area),
                             static_cast<double>(e2) / static_cast<double>(area)};
        const double q[3] = {l[0] * a.inv_w, l[1] * b.inv_w, l[2] * c.inv_w};
        const double inv_w = q[0] + q[1] + q[2];
        const double w = 1.0 / inv_w;  // eye depth at the sample
        const size_t i =
            static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x);
        if (!(w < depth[i])) continue;  // ties keep the earlier triangle
        depth[i] = w;
        Fragment& f = frags[i];
        f.tri = static_cast<std::int32_t>(ti);
        for (int k = 0; k < 3; ++k)
          f.weight[static_cast<size_t>(order[static_cast<size_t>(k)])] = q[k] * w;
      }
    }
  }
  return frags;
}

}  // namespace fixel::ref
