// set_planes (raster_active.hpp): at every covered pixel of random triangles the planes give
// the perspective-correct interpolation to the stated precision, and the Gouraud
// denominator shift keeps D in its window.
#include <cmath>
#include <random>

#include "fixel/raster_active.hpp"
#include "fixel_catch.hpp"

using namespace fixel;

namespace {

// Random oriented triangle within a 240 x 240 screen (Q.4), depths near / w in Q0.28 with a
// spread of up to `ratio`.
ScreenTriangle random_triangle(std::mt19937& rng, double ratio) {
  std::uniform_int_distribution<int32_t> pos(0, 240 * 16), small(-40 * 16, 40 * 16);
  std::uniform_real_distribution<double> zr(1.0, ratio);
  for (;;) {
    ScreenTriangle t;
    t.v[0].x_q4 = pos(rng);
    t.v[0].y_q4 = pos(rng);
    for (int k = 1; k < 3; ++k) {
      t.v[k].x_q4 = t.v[0].x_q4 + small(rng);
      t.v[k].y_q4 = t.v[0].y_q4 + small(rng);
    }
    const double z0 = std::ldexp(1.0, 20 + static_cast<int>(rng() % 8));
    for (int k = 0; k < 3; ++k) t.v[k].z = UQ4_28::from_raw(static_cast<uint32_t>(z0 / zr(rng)));
    const int64_t a = signed_area2(t.v[0], t.v[1], t.v[2]);
    if (a == 0) continue;
    if (a < 0) std::swap(t.v[1], t.v[2]);
    return t;
  }
}

// Calls fn(x, y, lambda) at every covered pixel of t (row_span's fill rule), with the exact
// screen barycentrics lambda_k = E_k / area2.
template <class Fn>
void for_each_covered(const ScreenTriangle& t, Fn fn) {
  const TriangleEdges e = make_edges(t);
  const double area = static_cast<double>(signed_area2(t.v[0], t.v[1], t.v[2]));
  int32_t y0 = 0, y1 = 0;
  row_range(t, &y0, &y1);
  for (int32_t y = y0; y < y1; ++y) {
    int32_t xb = 0, xe = 0;
    if (!row_span(e, y, -4096, 4096, &xb, &xe)) continue;
    for (int32_t x = xb; x < xe; ++x) {
      double lambda[3];
      for (int k = 0; k < 3; ++k)
        lambda[k] = static_cast<double>(e.e[k].at(pixel_centre_q4(x), pixel_centre_q4(y))) / area;
      fn(x, y, lambda);
    }
  }
}

double plane_value(const Plane& p, const ActiveTriangle& a, int32_t x, int32_t y) {
  return static_cast<int32_t>(plane_at(p, a, x, y));
}

}  // namespace

TEST_CASE("Gouraud planes: N / D is the perspective-correct colour at covered pixels") {
  std::mt19937 rng(31);
  std::uniform_int_distribution<int32_t> colour(0, 32768);
  // The vertex depths keep 15 bits relative to the largest (zeta), so the colour weights are
  // exact to 2^-15 z_max / z_k: about 0.008 levels where the depths differ by < 1.5x (nearly
  // every triangle of a scene), about 40 times that at a 40x spread (near-plane slivers).
  double worst[2] = {0, 0};  // depth spread 1.5, 40
  long pixels = 0, shifted = 0, entries = 0;
  for (int n = 0; n < 3000; ++n) {
    const int spread = n % 2;
    const ScreenTriangle t = random_triangle(rng, spread == 0 ? 1.5 : 40.0);
    int32_t attr[3][4];
    for (auto& v : attr) {
      for (int c = 0; c < 3; ++c) v[c] = colour(rng);
      v[3] = 32768;
    }
    const bool affine = n % 7 == 0;
    ActiveTriangle a{};
    set_planes(a, t, attr, 4, affine, a.v.gouraud);
    ++entries;
    if (a.d_shift != kNoDShift) ++shifted;
    for_each_covered(t, [&](int32_t x, int32_t y, const double lambda[3]) {
      double num[3] = {0, 0, 0}, den = 0;
      for (int k = 0; k < 3; ++k) {
        const double zeta = affine ? 1.0 : static_cast<double>(t.v[k].z.raw);
        den += lambda[k] * zeta;
        for (int c = 0; c < 3; ++c) num[c] += lambda[k] * zeta * attr[k][c];
      }
      const double d = plane_value(a.v.gouraud[3], a, x, y);
      REQUIRE(d > 0);
      if (a.d_shift != kNoDShift) {
        const double dd = std::ldexp(d, -a.d_shift);
        REQUIRE(dd >= 16383.0);
        REQUIRE(dd <= 65536.0);
      }
      for (int c = 0; c < 3; ++c) {
        const double got = plane_value(a.v.gouraud[c], a, x, y) / d * 255.0;  // D carries the 1.0
        const double want = num[c] / den * 255.0 / 32768.0;
        worst[spread] = std::max(worst[spread], std::abs(got - want));
      }
      ++pixels;
    });
  }
  INFO("pixels " << pixels << " worst colour error (8-bit levels) " << worst[0] << " / " << worst[1]
                 << " entries with a D shift " << shifted << " of " << entries);
  CHECK(pixels > 100000);
  CHECK(worst[0] < 0.01);
  CHECK(worst[1] < 0.4);
  CHECK(shifted > entries / 3);  // every depth ratio < 1.5 qualifies, most of the others not
}

TEST_CASE("Phong planes: the normal's direction is the perspective-correct interpolation") {
  std::mt19937 rng(57);
  double worst = 0;
  long pixels = 0;
  for (int n = 0; n < 2000; ++n) {
    const ScreenTriangle t = random_triangle(rng, 3.0);
    int32_t attr[3][4] = {};
    for (auto& v : attr) {
      // Unit-ish normals (Q1.15) within 60 degrees of each other: a lit surface.
      const double th = (rng() % 1000) / 1000.0, ph = (rng() % 1000) / 1000.0 * 6.28318;
      v[0] = static_cast<int32_t>(32767 * std::sin(th) * std::cos(ph));
      v[1] = static_cast<int32_t>(32767 * std::sin(th) * std::sin(ph));
      v[2] = static_cast<int32_t>(32767 * std::cos(th));
    }
    ActiveTriangle a{};
    set_planes(a, t, attr, 3, false, a.v.phong.normal);
    for_each_covered(t, [&](int32_t x, int32_t y, const double lambda[3]) {
      double want[3] = {0, 0, 0}, got[3];
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 3; ++c) want[c] += lambda[k] * static_cast<double>(t.v[k].z.raw) * attr[k][c];
      double lw = 0, lg = 0, dot = 0;
      for (int c = 0; c < 3; ++c) {
        got[c] = plane_value(a.v.phong.normal[c], a, x, y);
        REQUIRE(std::abs(got[c]) < std::ldexp(1.0, 29));
        lw += want[c] * want[c];
        lg += got[c] * got[c];
        dot += want[c] * got[c];
      }
      const double cosang = dot / std::sqrt(lw * lg);
      worst = std::max(worst, 1.0 - std::min(1.0, cosang));
      ++pixels;
    });
  }
  INFO("pixels " << pixels << " worst 1 - cos(angle) " << worst);
  CHECK(pixels > 100000);
  // zeta keeps 15 bits of the largest depth: at a 3x spread a weight is exact to 3 * 2^-15,
  // so the direction to about 1e-4 rad (1 - cos < 5e-9); the planes' own rounding is ~1e-7.
  CHECK(worst < 5e-9);
}
