// Sweep scenes (sweep_scene.hpp).
#include "sweep/sweep_scene.hpp"

#include <cmath>
#include <memory>

#include "src/core_mesh.hpp"

namespace fixel::bench {

SweepPoint with_triangles(SweepPoint p, long triangles) {
  // A UV sphere has 2 segments (rings - 1) triangles; with segments = 2 rings that is
  // 4 rings (rings - 1) = triangles.
  const double r = 0.5 + std::sqrt(0.25 + static_cast<double>(triangles) / 4.0);
  p.rings = std::max(3, static_cast<int>(std::lround(r)));
  p.segments = 2 * p.rings;
  return p;
}

host::LoadedScene make_sweep_scene(const SweepPoint& p) {
  host::LoadedScene ls;
  host::SceneSpec& s = ls.scene;
  s.path = "sweep";
  s.width = s.height = p.side;
  s.format = PixelFormat::rgb565_be;
  s.camera.eye = {0, 0, 3};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 1, 0};
  s.camera.fov_y_deg = 45;
  s.camera.near_plane = 0.1;
  s.camera.far_plane = 100;
  s.ambient = {0.1, 0.1, 0.1};
  for (int i = 0; i < p.lights; ++i) {
    host::LightSpec l;
    l.type = host::LightType::directional;
    const double a = 6.2831853 * i / p.lights;
    // Around (1, 1, 1): tilted by up to 0.3 rad in a circle, so every light lights the front.
    l.direction = {1 + 0.5 * std::cos(a) * (p.lights > 1), 1 + 0.5 * std::sin(a) * (p.lights > 1), 1};
    const double k = 1.0 / p.lights;
    l.intensity = {k, k, k};
    s.lights.push_back(l);
  }
  host::MaterialSpec m;
  m.kd = {0.7, 0.35, 0.14};
  m.ka = m.kd;
  m.ks = {0.5, 0.5, 0.5};
  m.n = 32;
  m.model = host::SpecularModel::phong;
  s.materials["orange"] = m;
  host::Object o;
  o.mesh.kind = "sphere";
  o.mesh.segments = p.segments;
  o.mesh.rings = p.rings;
  o.mesh.radius = 1;
  o.material = "orange";
  o.shading = p.shading;
  s.objects.push_back(o);
  const host::Mesh built = host::build_mesh(o.mesh);
  auto core = std::make_shared<const host::CoreMesh>(host::to_core_mesh(built, "sweep"));
  ls.meshes.push_back(std::make_shared<const host::Mesh>(host::dequantised(*core)));
  ls.core_meshes.push_back(core);
  return ls;
}

}  // namespace fixel::bench
