// Overflow-safety sweep: single triangles whose eye-space coordinates sweep the
// whole documented safe range (geometry.hpp: eye |x|, |y|, |z| < 2^15, model-view entries
// < 2^15, Q4.12 model positions) and beyond it.
//  - Inside the range and on screen: the core's coverage equals, pixel for pixel, an
//    independent evaluation of the fill rule (raster_triangle.hpp) on the exactly projected
//    vertices. Every value is a power-of-two multiple, so the fixed-point pipeline computes
//    the same snapped vertices the double math does, at every depth.
//  - Vertices far off screen but inside the range (guard band and clipping): every lit pixel
//    is within one pixel of the true triangle, every pixel more than one pixel inside it is lit.
//  - Beyond the range (eye coordinates past 2^15, saturating model scales, depths past far):
//    the triangle is clipped, culled or the frame refused, and no pixel is lit outside the
//    true triangle's screen bounding box (plus one pixel): no wrap-around.
// The triangles are emissive white on black, so a lit pixel is a covered pixel.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "fixel/framebuffer.hpp"
#include "fixel/renderer.hpp"
#include "fixel_catch.hpp"

namespace {

using namespace fixel;

constexpr int kW = 64, kH = 64;
constexpr double kFocal = 32;  // 90 degrees across 64 pixels

struct Frame {
  bool refused = false;
  std::vector<uint8_t> lit;  // kW * kH
  RenderStats stats;
};

// Renders the triangle whose model positions are p (Q4.12 raw) under the model transform
// x' = s * x + t (s, t as Q16.16 raw; the camera is the identity), culling off.
Frame render(const int16_t p[3][3], int32_t s_raw, const int32_t t_raw[3], double near_plane, double far_plane) {
  MeshPosition pos[3];
  for (int i = 0; i < 3; ++i)
    pos[i] = {Q4_12::from_raw(p[i][0]), Q4_12::from_raw(p[i][1]), Q4_12::from_raw(p[i][2])};
  const MeshTriangle tri{{0, 1, 2}};
  Mesh mesh;
  mesh.positions = pos;
  mesh.triangles = &tri;
  mesh.vertex_count = 3;
  mesh.triangle_count = 1;
  Material mat{};
  mat.ie = {Q16_16::one(), Q16_16::one(), Q16_16::one()};
  mat.shininess_q16 = 1u << 16;
  SceneObject obj;
  obj.mesh = &mesh;
  obj.material = &mat;
  obj.shading = Shading::flat;
  obj.cull_backfaces = false;
  for (int i = 0; i < 3; ++i) {
    obj.model.m[i][i] = Q16_16::from_raw(s_raw);
    obj.model.m[i][3] = Q16_16::from_raw(t_raw[i]);
  }
  Scene scene;
  scene.objects = &obj;
  scene.object_count = 1;
  scene.camera.focal_px = Q16_16::from_int(static_cast<int32_t>(kFocal));
  scene.camera.near_plane = Q16_16::from_raw(static_cast<int32_t>(std::lround(near_plane * 65536)));
  scene.camera.far_plane = Q16_16::from_raw(static_cast<int32_t>(std::lround(far_plane * 65536)));
  scene.lighting.view_dir = {Q2_30::zero(), Q2_30::zero(), Q2_30::one()};

  RenderTarget target;
  target.width = kW;
  target.height = kH;
  target.format = PixelFormat::rgb888;
  RendererLimits limits;
  limits.max_width = kW;
  limits.max_height = kH;
  limits.max_vertices = 3;
  limits.max_triangles = 1;
  limits.max_objects = 1;
  std::vector<uint8_t> arena(Renderer::arena_bytes(limits));
  Renderer r(limits, arena.data(), arena.size());
  REQUIRE(r.ok());
  std::vector<uint8_t> pixels(static_cast<size_t>(kW) * kH * 3, 0);
  FramebufferSink sink(pixels.data(), kW, kH, PixelFormat::rgb888, kW * 3);
  Frame f;
  r.render(scene, target, sink, &f.stats);
  f.refused = f.stats.frame_refused;
  f.lit.assign(static_cast<size_t>(kW) * kH, 0);
  for (size_t i = 0; i < f.lit.size(); ++i) f.lit[i] = pixels[3 * i] != 0;
  if (!f.refused) {
    const auto n = static_cast<uint32_t>(std::count(f.lit.begin(), f.lit.end(), uint8_t{1}));
    CHECK(n == f.stats.pixels_covered);
    CHECK(f.stats.pixels_shaded == f.stats.pixels_covered);
  }
  return f;
}

struct ScreenPt {
  double x, y;
};

// The exact screen position (pixels, y down) of eye point e.
ScreenPt project(const double e[3]) {
  const double w = -e[2];
  return {kW / 2.0 + kFocal * e[0] / w, kH / 2.0 - kFocal * e[1] / w};
}

// The fill rule of raster_triangle.hpp, restated: snapped Q.4 vertices, centres at
// (16x + 8, 16y + 8), E > 0 inside or E == 0 on a top-left edge.
std::vector<uint8_t> reference_coverage(ScreenPt a, ScreenPt b, ScreenPt c) {
  auto snap = [](double v) { return static_cast<int64_t>(std::floor(v * 16 + 0.5)); };
  int64_t x[3] = {snap(a.x), snap(b.x), snap(c.x)}, y[3] = {snap(a.y), snap(b.y), snap(c.y)};
  const int64_t area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
  std::vector<uint8_t> m(static_cast<size_t>(kW) * kH, 0);
  if (area == 0) return m;
  if (area < 0) std::swap(x[1], x[2]), std::swap(y[1], y[2]);
  for (int py = 0; py < kH; ++py)
    for (int px = 0; px < kW; ++px) {
      const int64_t sx = 16 * px + 8, sy = 16 * py + 8;
      bool in = true;
      for (int k = 0; k < 3 && in; ++k) {
        const int i = (k + 1) % 3, j = (k + 2) % 3;
        const int64_t A = y[i] - y[j], B = x[j] - x[i];
        const int64_t e = (sy - y[i]) * (x[j] - x[i]) - (sx - x[i]) * (y[j] - y[i]);
        in = e > 0 || (e == 0 && (A > 0 || (A == 0 && B > 0)));
      }
      m[static_cast<size_t>(py * kW + px)] = in;
    }
  return m;
}

// Signed distance (pixels) from the centre of pixel (px, py) to the triangle: < 0 inside.
double distance_to(ScreenPt a, ScreenPt b, ScreenPt c, int px, int py) {
  const double x = px + 0.5, y = py + 0.5;
  const double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
  if (area < 0) std::swap(b, c);
  const ScreenPt v[3] = {a, b, c};
  double worst = -INFINITY;
  for (int k = 0; k < 3; ++k) {
    const ScreenPt p = v[k], q = v[(k + 1) % 3];
    const double len = std::hypot(q.x - p.x, q.y - p.y);
    // Inside is where the y-down cross product is positive (as the core's E > 0).
    const double d = -((y - p.y) * (q.x - p.x) - (x - p.x) * (q.y - p.y)) / len;
    worst = std::max(worst, d);
  }
  return worst;
}

// Eye position of model point p (Q4.12 raw) under x' = s x + t, all exact in double.
void eye_of(const int16_t p[3], int32_t s_raw, const int32_t t_raw[3], double e[3]) {
  for (int k = 0; k < 3; ++k) e[k] = p[k] / 4096.0 * (s_raw / 65536.0) + t_raw[k] / 65536.0;
}

}  // namespace

TEST_CASE("overflow sweep: inside the safe range coverage equals the reference at every depth", "[overflow]") {
  std::mt19937 rng(8);
  std::uniform_int_distribution<int> sub(-16 * 40, 16 * 40);  // screen offsets from the centre, Q.4
  int cases = 0, nonempty = 0;
  // Depth w = 2^k; model scale s = w / 4, so the triangle sits at model z = -4 and an
  // offset of d/16 pixels is the model coordinate d/128 (exact in Q4.12 for every k).
  for (int k = -6; k <= 14; ++k) {
    const double w = std::ldexp(1.0, k);
    const int32_t s_raw = static_cast<int32_t>(std::ldexp(1.0, k - 2 + 16));
    const int32_t t_raw[3] = {0, 0, 0};
    const double near_plane = std::max(w / 8, 1.0 / 1024), far_plane = std::min(w * 8, 32767.0);
    for (int n = 0; n < 12; ++n) {
      int16_t p[3][3];
      for (auto& v : p) {
        v[0] = static_cast<int16_t>(sub(rng) * 32);   // d/128 in Q4.12 = d * 32
        v[1] = static_cast<int16_t>(sub(rng) * 32);
        v[2] = static_cast<int16_t>(-4 * 4096);
      }
      ScreenPt s[3];
      for (int i = 0; i < 3; ++i) {
        double e[3];
        eye_of(p[i], s_raw, t_raw, e);
        s[i] = project(e);
      }
      const Frame f = render(p, s_raw, t_raw, near_plane, far_plane);
      INFO("depth 2^" << k << ", triangle " << n);
      REQUIRE(!f.refused);
      CHECK(f.stats.triangles_clipped == 0);
      CHECK(f.lit == reference_coverage(s[0], s[1], s[2]));
      ++cases;
      nonempty += f.stats.pixels_covered > 0;
    }
  }
  CHECK(cases == 21 * 12);
  CHECK(nonempty > cases / 2);  // the sweep really draws something
}

TEST_CASE("overflow sweep: far off screen inside the range clipped without artefacts", "[overflow]") {
  std::mt19937 rng(9);
  int cases = 0, clipped = 0;
  // Vertices up to 2^13 pixels off screen (eye |x| up to 2^15 w / 64), depths 2^-4 .. 2^8.
  for (int k = -4; k <= 8; ++k) {
    const double w = std::ldexp(1.0, k);
    for (int reach = 6; reach <= 13; ++reach) {
      // Model scale so that the farthest vertex is near the Q4.12 limit.
      const double eye_reach = std::ldexp(1.0, reach) * w / kFocal;
      if (eye_reach >= 16384) continue;  // eye |x| near 2^15: beyond the range, next case
      const double s = std::min(std::ldexp(1.0, static_cast<int>(std::ceil(std::log2(eye_reach / 7.0)))), 16384.0);
      const int32_t s_raw = static_cast<int32_t>(s * 65536);
      const int32_t t_raw[3] = {0, 0, static_cast<int32_t>(-w * 65536)};
      std::uniform_real_distribution<double> off(-std::ldexp(1.0, reach), std::ldexp(1.0, reach));
      for (int n = 0; n < 6; ++n) {
        int16_t p[3][3];
        ScreenPt sp[3];
        for (int i = 0; i < 3; ++i) {
          // One vertex near the screen, the others far out.
          const double ox = i == 0 ? off(rng) / std::ldexp(1.0, reach) * 24 : off(rng);
          const double oy = i == 0 ? off(rng) / std::ldexp(1.0, reach) * 24 : off(rng);
          p[i][0] = static_cast<int16_t>(std::lround(ox * w / kFocal / s * 4096));
          p[i][1] = static_cast<int16_t>(std::lround(-oy * w / kFocal / s * 4096));
          p[i][2] = 0;
          double e[3];
          eye_of(p[i], s_raw, t_raw, e);
          sp[i] = project(e);
        }
        const Frame f = render(p, s_raw, t_raw, std::max(w / 8, 1.0 / 1024), std::min(w * 8, 32767.0));
        INFO("depth 2^" << k << ", reach 2^" << reach << " px, triangle " << n);
        REQUIRE(!f.refused);
        clipped += f.stats.triangles_clipped > 0;
        int outside = 0, missing = 0;
        for (int y = 0; y < kH; ++y)
          for (int x = 0; x < kW; ++x) {
            const double d = distance_to(sp[0], sp[1], sp[2], x, y);
            const bool lit = f.lit[static_cast<size_t>(y * kW + x)] != 0;
            outside += lit && d > 1.0;
            missing += !lit && d < -1.0;
          }
        CHECK(outside == 0);
        CHECK(missing == 0);
        ++cases;
      }
    }
  }
  CHECK(cases >= 11 * 8 * 6);
  CHECK(clipped > 0);  // the guard band was really exercised
}

TEST_CASE("overflow sweep: beyond the safe range refused or clipped and never wrapped", "[overflow]") {
  std::mt19937 rng(10);
  std::uniform_int_distribution<int> q412(-32768, 32767);
  int cases = 0, drawn = 0;
  // Model scales from 2^10 up to the Q16.16 limit (32767.99, where larger scales saturate on
  // input), translations down to -32768, positions anywhere in Q4.12: eye coordinates up
  // to 2^18, far beyond the 2^15 the pipeline carries.
  for (int ks = 10; ks <= 18; ++ks) {
    const int32_t s_raw = ks >= 15 ? INT32_MAX : static_cast<int32_t>(std::ldexp(1.0, ks + 16));
    for (int kz = 8; kz <= 20; kz += 2) {
      const double w = std::ldexp(1.0, kz);
      const double tz = std::max(-w, -32768.0);
      const int32_t t_raw[3] = {0, 0, static_cast<int32_t>(std::max(tz * 65536, double{INT32_MIN}))};
      for (int n = 0; n < 8; ++n) {
        int16_t p[3][3];
        ScreenPt sp[3];
        bool behind = false;
        double reach = 0;  // largest |eye coordinate|
        for (int i = 0; i < 3; ++i) {
          for (int c = 0; c < 3; ++c) p[i][c] = static_cast<int16_t>(q412(rng));
          // The true eye point: the exact product of the inputs as given (the pipeline's
          // Q16.16 eye coordinates overflow beyond 2^15; the inputs themselves cannot).
          double e[3];
          eye_of(p[i], s_raw, t_raw, e);
          behind = behind || e[2] >= 0;
          for (double c : e) reach = std::max(reach, std::fabs(c));
          sp[i] = project(e);
        }
        const Frame f = render(p, s_raw, t_raw, 1.0, 32767.0);
        INFO("scale 2^" << ks << ", depth 2^" << kz << ", triangle " << n);
        ++cases;
        if (f.refused) continue;
        drawn += f.stats.pixels_covered > 0;
        if (behind) continue;  // crosses the eye plane: its screen bounds are unbounded
        const double x0 = std::min({sp[0].x, sp[1].x, sp[2].x}) - 1, x1 = std::max({sp[0].x, sp[1].x, sp[2].x}) + 1;
        const double y0 = std::min({sp[0].y, sp[1].y, sp[2].y}) - 1, y1 = std::max({sp[0].y, sp[1].y, sp[2].y}) + 1;
        int outside = 0;
        for (int y = 0; y < kH; ++y)
          for (int x = 0; x < kW; ++x)
            if (f.lit[static_cast<size_t>(y * kW + x)] && (x + 0.5 < x0 || x + 0.5 > x1 || y + 0.5 < y0 || y + 0.5 > y1))
              ++outside;
        if (outside != 0) {
          UNSCOPED_INFO("screen " << sp[0].x << "," << sp[0].y << " " << sp[1].x << "," << sp[1].y << " " << sp[2].x
                                  << "," << sp[2].y << "; covered " << f.stats.pixels_covered << " clipped "
                                  << f.stats.triangles_clipped << " culled " << f.stats.triangles_culled
                                  << "; largest eye coordinate " << reach);
        }
        CHECK(outside == 0);
      }
    }
  }
  CHECK(cases == 9 * 7 * 8);
  CHECK(drawn > 0);
}
