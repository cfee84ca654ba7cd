// The scene every packaging example renders: a unit cube (Q4.12 corners, 12 triangles),
// flat shaded, one directional light, 64 x 48 RGB565, through the line-sink API of the
// core. Header-only and freestanding (no stdio, no heap, no float), so the host
// consumers (examples/consumers/*) and the Cortex-M4F image (examples/m4f-baremetal)
// render and report exactly the same frame.
//
// What a consumer checks by itself (render_cube().ok): the frame completed in order;
// the pixels that differ from the background, counted by the sink, equal the renderer's
// pixels_covered and pixels_shaded; and the triangles drawn equal twice the faces that
// face the camera, computed here from the integer rotation (a convex cube in general
// position shows three). The frame hash (ChecksumSink's FNV-1a) is what the packaging
// tests compare with a host render of the same header by the project's own build.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "fixel/checksum_sink.hpp"
#include "fixel/renderer.hpp"

namespace fixel_cube {

using fixel::Q16_16;
using fixel::Q2_30;
using fixel::Q4_12;

constexpr uint16_t kWidth = 64;
constexpr uint16_t kHeight = 48;
constexpr fixel::PixelFormat kFormat = fixel::PixelFormat::rgb565_be;

// Model rotation Rx(a) * Ry(b) with cos a = 12/13, sin a = 5/13, cos b = 4/5, sin b = 3/5:
// exact rationals over 65, so the visible faces can be counted in integers below.
constexpr int32_t kRotDen = 65;
constexpr int32_t kRotNum[3][3] = {{52, 0, 39}, {15, 60, -20}, {-36, 25, 48}};
// The cube's centre in eye space is (0, 0, -kDistance); the camera is the identity.
constexpr int32_t kDistance = 4;

// Corner i is (+-1, +-1, +-1) with bit 0 = x, bit 1 = y, bit 2 = z set for +1.
constexpr Q4_12 corner(int i, int bit) noexcept { return Q4_12::from_int((i >> bit) & 1 ? 1 : -1); }
constexpr fixel::MeshPosition corner(int i) noexcept { return {corner(i, 0), corner(i, 1), corner(i, 2)}; }
constexpr fixel::MeshPosition kPositions[8] = {corner(0), corner(1), corner(2), corner(3),
                                               corner(4), corner(5), corner(6), corner(7)};
// Two triangles per face, counter-clockwise seen from outside, faces in the order
// +x, -x, +y, -y, +z, -z.
constexpr fixel::MeshTriangle kTriangles[12] = {
    {{1, 3, 7}}, {{1, 7, 5}}, {{0, 4, 6}}, {{0, 6, 2}}, {{2, 6, 7}}, {{2, 7, 3}},
    {{0, 1, 5}}, {{0, 5, 4}}, {{4, 5, 7}}, {{4, 7, 6}}, {{0, 2, 3}}, {{0, 3, 1}},
};

// The winding is outward: (b - a) x (c - a) points away from the centre.
constexpr int32_t coord(int v, int axis) noexcept { return ((v >> axis) & 1) ? 1 : -1; }
constexpr bool outward(const fixel::MeshTriangle& t) noexcept {
  int32_t e1[3] = {}, e2[3] = {}, n[3] = {};
  int32_t centroid_dot = 0;
  for (int k = 0; k < 3; ++k) {
    e1[k] = coord(t.v[1], k) - coord(t.v[0], k);
    e2[k] = coord(t.v[2], k) - coord(t.v[0], k);
  }
  n[0] = e1[1] * e2[2] - e1[2] * e2[1];
  n[1] = e1[2] * e2[0] - e1[0] * e2[2];
  n[2] = e1[0] * e2[1] - e1[1] * e2[0];
  for (int k = 0; k < 3; ++k) centroid_dot += n[k] * (coord(t.v[0], k) + coord(t.v[1], k) + coord(t.v[2], k));
  return centroid_dot > 0;
}
static_assert(outward(kTriangles[0]) && outward(kTriangles[1]) && outward(kTriangles[2]) &&
                  outward(kTriangles[3]) && outward(kTriangles[4]) && outward(kTriangles[5]) &&
                  outward(kTriangles[6]) && outward(kTriangles[7]) && outward(kTriangles[8]) &&
                  outward(kTriangles[9]) && outward(kTriangles[10]) && outward(kTriangles[11]),
              "cube triangles wind counter-clockwise seen from outside");

// Faces that face the camera at the origin: with R n the rotated face normal (a column of
// R, signed) and the face centre R n + (0, 0, -d), the camera sees the face when
// n . (camera - centre) = -1 + d (R n)_z > 0, i.e. d * num > den for num = +-R[2][axis].
constexpr int visible_faces() noexcept {
  int faces = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const int32_t num = kRotNum[2][axis];
    if (kDistance * num > kRotDen) ++faces;   // the + face of this axis
    if (-kDistance * num > kRotDen) ++faces;  // the - face
  }
  return faces;
}

// Counts the pixels that differ from the (black) background and hashes the frame.
class CountingSink final : public fixel::LineSink {
 public:
  bool begin_frame(const fixel::FrameInfo& info) noexcept override {
    info_ = info;
    return hash_.begin_frame(info);
  }
  bool write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept override {
    for (uint16_t line = 0; line < count; ++line) {
      const uint8_t* p = data + line * info_.stride;
      for (uint16_t x = 0; x < info_.width; ++x) {
        if ((p[2 * x] | p[2 * x + 1]) != 0) ++lit_;
      }
    }
    return hash_.write_lines(y, count, data);
  }
  void end_frame(bool ok) noexcept override { hash_.end_frame(ok); }

  const fixel::ChecksumSink& hash() const noexcept { return hash_; }
  uint32_t lit() const noexcept { return lit_; }

 private:
  fixel::FrameInfo info_{};
  fixel::ChecksumSink hash_;
  uint32_t lit_ = 0;
};

struct Result {
  uint32_t hash = 0;
  uint32_t pixels_covered = 0;
  uint32_t pixels_lit = 0;
  uint32_t triangles_drawn = 0;
  uint32_t triangles_expected = 0;
  bool ok = false;
};

constexpr fixel::RgbQ16 grey(int32_t num, int32_t den) noexcept {
  return {Q16_16::ratio(num, den), Q16_16::ratio(num, den), Q16_16::ratio(num, den)};
}

inline fixel::Scene make_scene(fixel::SceneObject& object, fixel::Material& material) noexcept {
  material = fixel::Material{};
  material.ka = {Q16_16::ratio(1, 4), Q16_16::ratio(1, 5), Q16_16::ratio(1, 8)};
  material.kd = {Q16_16::ratio(3, 4), Q16_16::ratio(1, 2), Q16_16::ratio(1, 4)};
  material.ks = grey(0, 1);
  material.ie = grey(0, 1);
  material.shininess_q16 = 1u << 16;
  material.model = fixel::SpecularModel::phong;
  material.spec = nullptr;

  static const fixel::Mesh mesh{kPositions, nullptr, kTriangles, 8, 12};
  object = fixel::SceneObject{};
  object.mesh = &mesh;
  object.material = &material;
  object.shading = fixel::Shading::flat;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) object.model.m[r][c] = Q16_16::ratio(kRotNum[r][c], kRotDen);
  }
  object.model.m[2][3] = Q16_16::from_int(-kDistance);

  fixel::Scene scene;
  scene.objects = &object;
  scene.object_count = 1;
  scene.camera.focal_px = Q16_16::from_int(48);
  scene.lighting = fixel::LightingEnv{};
  scene.lighting.ambient = grey(1, 1);
  scene.lighting.light_count = 1;
  fixel::Light& light = scene.lighting.lights[0];
  light.type = fixel::LightType::directional;
  light.intensity = grey(4, 5);
  light.direction = {Q2_30::zero(), Q2_30::ratio(3, 5), Q2_30::ratio(4, 5)};  // toward the light
  light.kc = Q16_16::one();
  scene.lighting.viewer = fixel::Viewer::infinite;
  scene.lighting.view_dir = {Q2_30::zero(), Q2_30::zero(), Q2_30::one()};
  scene.background = {0, 0, 0};
  return scene;
}

// Renders the frame once. `arena` must hold fixel::Renderer::arena_bytes of the limits
// (a few KiB; 8 KiB is plenty).
inline Result render_cube(void* arena, size_t arena_size) noexcept {
  fixel::RendererLimits limits;
  limits.max_width = kWidth;
  limits.max_height = kHeight;
  limits.max_bytes_per_pixel = 2;
  limits.max_vertices = 8;
  limits.max_triangles = 12;
  limits.max_active = 16;
  limits.shade_cache = 8;
  fixel::RenderTarget target;
  target.width = kWidth;
  target.height = kHeight;
  target.format = kFormat;

  Result r;
  r.triangles_expected = 2u * static_cast<uint32_t>(visible_faces());
  if (fixel::Renderer::arena_bytes(limits) > arena_size) return r;
  fixel::Renderer renderer(limits, arena, arena_size);
  fixel::SceneObject object;
  fixel::Material material;
  const fixel::Scene scene = make_scene(object, material);
  CountingSink sink;
  fixel::RenderStats stats;
  const bool rendered = renderer.ok() && renderer.render(scene, target, sink, &stats);
  r.hash = sink.hash().hash();
  r.pixels_covered = stats.pixels_covered;
  r.pixels_lit = sink.lit();
  r.triangles_drawn = stats.triangles_drawn;
  r.ok = rendered && sink.hash().complete() && sink.hash().in_order() && sink.hash().lines() == kHeight &&
         r.pixels_covered > 0 && r.pixels_lit == r.pixels_covered && stats.pixels_shaded == r.pixels_covered &&
         r.triangles_drawn == r.triangles_expected;
  return r;
}

// "FIXEL CUBE hash=<h> covered=<n> lit=<n> drawn=<n> expected=<n> ok=<0|1>\n" into buf
// (freestanding: no printf on the bare-metal side). Returns the length, 0 if buf is short.
inline size_t format_result(const Result& r, char* buf, size_t size) noexcept {
  size_t n = 0;
  auto put = [&](const char* s) {
    while (*s && n + 1 < size) buf[n++] = *s++;
  };
  auto num = [&](uint32_t v) {
    char digits[10];
    int k = 0;
    do {
      digits[k++] = static_cast<char>('0' + v % 10u);
      v /= 10u;
    } while (v != 0 && k < 10);
    while (k > 0 && n + 1 < size) buf[n++] = digits[--k];
  };
  put("FIXEL CUBE hash=");
  num(r.hash);
  put(" covered=");
  num(r.pixels_covered);
  put(" lit=");
  num(r.pixels_lit);
  put(" drawn=");
  num(r.triangles_drawn);
  put(" expected=");
  num(r.triangles_expected);
  put(r.ok ? " ok=1\n" : " ok=0\n");
  if (n + 1 >= size) return 0;
  buf[n] = '\0';
  return n;
}

}  // namespace fixel_cube
