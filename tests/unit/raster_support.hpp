// Test helpers for the rasterizer tests (raster_*, geom_*, clip_*): building fixed-point
// scenes from doubles, an in-memory frame, and tiny hand-made meshes.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "fixel/framebuffer.hpp"
#include "fixel/lighting_fast.hpp"
#include "fixel/renderer.hpp"
#include "model/fixed_convert.hpp"
#include "model/mesh.hpp"
#include "src/core_mesh.hpp"

namespace rtest {

using namespace fixel;

inline Q16_16 q16(double v) { return to_fixed_sat<Q16_16>(v); }
inline Q2_30 q30(double v) { return to_fixed_sat<Q2_30>(v); }

struct V3 {
  double x, y, z;
};
inline V3 sub(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 unit(V3 a) {
  const double l = std::sqrt(dot(a, a));
  return {a.x / l, a.y / l, a.z / l};
}

// Rows of a world -> eye look-at matrix (double), eye-space -Z forward.
struct LookAt {
  V3 r[3];
  V3 eye;
  V3 apply_dir(V3 d) const { return {dot(r[0], d), dot(r[1], d), dot(r[2], d)}; }
};
inline LookAt look_at(V3 eye, V3 target, V3 up) {
  const V3 f = unit(sub(target, eye));
  const V3 s = unit(cross(f, up));
  const V3 u = cross(s, f);
  return {{s, u, {-f.x, -f.y, -f.z}}, eye};
}

inline Camera make_camera(const LookAt& la, int height, double fov_y_deg, double znear, double zfar) {
  Camera c;
  const double rows[3][3] = {{la.r[0].x, la.r[0].y, la.r[0].z},
                             {la.r[1].x, la.r[1].y, la.r[1].z},
                             {la.r[2].x, la.r[2].y, la.r[2].z}};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) c.view.m[i][j] = q16(rows[i][j]);
    c.view.m[i][3] = q16(-(rows[i][0] * la.eye.x + rows[i][1] * la.eye.y + rows[i][2] * la.eye.z));
  }
  const double pi = 3.14159265358979323846;
  c.focal_px = q16((height / 2.0) / std::tan(fov_y_deg * pi / 360.0));
  c.near_plane = q16(znear);
  c.far_plane = q16(zfar);
  return c;
}

inline Mat4<Q16_16> translate_scale(double tx, double ty, double tz, double s) {
  Mat4<Q16_16> m = Mat4<Q16_16>::identity();
  for (int i = 0; i < 3; ++i) m.m[i][i] = q16(s);
  m.m[0][3] = q16(tx);
  m.m[1][3] = q16(ty);
  m.m[2][3] = q16(tz);
  return m;
}

inline RgbQ16 rgb(double r, double g, double b) { return {q16(r), q16(g), q16(b)}; }

// A material with its specular table (owned).
struct OwnedMaterial {
  Material m{};
  std::unique_ptr<SpecTable> table;
};
inline std::unique_ptr<OwnedMaterial> make_material(RgbQ16 ka, RgbQ16 kd, RgbQ16 ks, double n,
                                                    bool blinn = false) {
  auto om = std::make_unique<OwnedMaterial>();
  om->table = std::make_unique<SpecTable>();
  const uint32_t nq = static_cast<uint32_t>(n * 65536.0 + 0.5);
  build_spec_table(nq, *om->table);
  om->m.ka = ka;
  om->m.kd = kd;
  om->m.ks = ks;
  om->m.ie = rgb(0, 0, 0);
  om->m.shininess_q16 = nq;
  om->m.model = blinn ? SpecularModel::blinn : SpecularModel::phong;
  om->m.spec = om->table.get();
  return om;
}

// Directional light given in world space, converted to eye space.
inline Light directional(const LookAt& la, V3 to_light_world, double intensity = 1.0) {
  const V3 d = unit(la.apply_dir(unit(to_light_world)));
  Light l{};
  l.type = LightType::directional;
  l.intensity = rgb(intensity, intensity, intensity);
  l.direction = {q30(d.x), q30(d.y), q30(d.z)};
  l.kc = Q16_16::one();
  return l;
}

inline LightingEnv lighting(RgbQ16 ambient, const std::vector<Light>& lights) {
  LightingEnv env{};
  env.ambient = ambient;
  env.light_count = static_cast<uint8_t>(lights.size());
  for (size_t i = 0; i < lights.size(); ++i) env.lights[i] = lights[i];
  env.viewer = Viewer::infinite;
  env.view_dir = {Q2_30::zero(), Q2_30::zero(), Q2_30::one()};
  return env;
}

// A fixed-point mesh built from a host mesh (h3's converter), kept alive with its view.
struct TestMesh {
  fixel::host::CoreMesh core;
  Mesh mesh;
  double scale = 1;  // model matrix scale the core mesh needs
};
inline std::unique_ptr<TestMesh> core_of(const fixel::host::Mesh& m) {
  auto t = std::make_unique<TestMesh>();
  t->core = fixel::host::to_core_mesh(m, "test mesh");
  t->mesh = t->core.view();
  t->scale = std::ldexp(1.0, t->core.scale_log2);
  return t;
}

// Mesh from explicit double positions (no normals) and triangles.
inline std::unique_ptr<TestMesh> mesh_of(const std::vector<V3>& p,
                                        const std::vector<std::array<uint32_t, 3>>& tris) {
  fixel::host::Mesh m;
  for (const V3& v : p) m.positions.push_back({v.x, v.y, v.z});
  m.triangles = tris;
  fixel::host::compute_normals(m);
  return core_of(m);
}

// The standard scene S1: 48 x 24 UV sphere, camera (0,0,3) -> origin, fov 45, near 0.1,
// far 100, L = normalize(1,1,1), Ia = 0.1, Kd = 0.7 (1, 0.5, 0.2), Ka = Kd, Ks = 0.5, n = 32.
struct S1 {
  std::unique_ptr<TestMesh> mesh;
  std::unique_ptr<OwnedMaterial> mat;
  SceneObject obj;
  Scene scene;
  S1(Shading shading, int height = 240) {
    mesh = core_of(fixel::host::make_sphere(48, 24, 1.0));
    const RgbQ16 kd = rgb(0.7, 0.35, 0.14);
    mat = make_material(kd, kd, rgb(0.5, 0.5, 0.5), 32);
    const LookAt la = look_at({0, 0, 3}, {0, 0, 0}, {0, 1, 0});
    scene.camera = make_camera(la, height, 45, 0.1, 100);
    obj.mesh = &mesh->mesh;
    obj.model = translate_scale(0, 0, 0, mesh->scale);
    obj.material = &mat->m;
    obj.shading = shading;
    scene.objects = &obj;
    scene.object_count = 1;
    scene.lighting = lighting(rgb(0.1, 0.1, 0.1), {directional(la, {1, 1, 1})});
  }
};

// Renders into a frame buffer of the target's format; returns the stats.
struct Frame {
  std::vector<uint8_t> pixels;
  RenderStats stats;
  bool ok = false;
};
inline Frame render(const Scene& s, const RenderTarget& t, RendererLimits lim = {}) {
  uint32_t nv = 0, nt = 0;
  for (uint16_t o = 0; o < s.object_count; ++o) {
    nv += s.objects[o].mesh->vertex_count;
    nt += s.objects[o].mesh->triangle_count;
  }
  if (lim.max_vertices == 0) lim.max_vertices = nv;
  if (lim.max_triangles == 0) lim.max_triangles = nt;
  if (lim.max_objects < s.object_count) lim.max_objects = s.object_count;
  if (lim.max_width < t.width) lim.max_width = t.width;
  if (lim.max_height < t.height) lim.max_height = t.height;
  if (lim.max_band_lines < t.band_lines) lim.max_band_lines = t.band_lines;
  std::vector<uint8_t> arena(Renderer::arena_bytes(lim));
  Renderer r(lim, arena.data(), arena.size());
  Frame f;
  const size_t stride = line_bytes(t.format, t.width);
  f.pixels.assign(stride * t.height, 0);
  FramebufferSink sink(f.pixels.data(), t.width, t.height, t.format, stride);
  f.ok = r.render(s, t, sink, &f.stats);
  return f;
}

}  // namespace rtest

namespace rtest {

// An unlit material that shows `ie` exactly (emission only), for coverage/depth tests.
inline std::unique_ptr<OwnedMaterial> emissive(double r, double g, double b) {
  auto m = make_material(rgb(0, 0, 0), rgb(0, 0, 0), rgb(0, 0, 0), 1);
  m->m.ie = rgb(r, g, b);
  return m;
}

// A camera at the origin looking down -Z (eye space = world space).
inline Camera eye_camera(int height, double fov_y_deg = 60, double znear = 0.1, double zfar = 100) {
  return make_camera(look_at({0, 0, 0}, {0, 0, -1}, {0, 1, 0}), height, fov_y_deg, znear, zfar);
}

inline const uint8_t* px888(const Frame& f, int width, int x, int y) {
  return f.pixels.data() + (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 3;
}

}  // namespace rtest
