// Crease-angle normals (model/mesh_normals.hpp) and their use by the scene loader:
// vertex counts, flat versus smooth normals, smoothing groups, the scene's crease_deg.
#include <cmath>
#include <set>

#include "fixel_catch.hpp"
#include "model/errors.hpp"
#include "model/mesh.hpp"
#include "model/mesh_normals.hpp"
#include "model/view.hpp"

using namespace fixel::host;

namespace {

const std::string kData = std::string(FIXEL_SOURCE_DIR) + "/tests/data/bake/";

Mesh obj(const std::string& name, double crease) {
  MeshSpec s;
  s.kind = "obj";
  s.file = kData + name;
  return build_mesh(s, crease);
}

Vec3d unit_face_normal(const Mesh& m, const std::array<std::uint32_t, 3>& t) {
  return normalize(cross(minus(m.positions[t[1]], m.positions[t[0]]), minus(m.positions[t[2]], m.positions[t[0]])));
}

// Every corner's normal is its own triangle's face normal.
bool all_flat(const Mesh& m) {
  for (const auto& t : m.triangles) {
    const Vec3d f = unit_face_normal(m, t);
    for (auto i : t)
      if (dot(m.normals[i], f) < 1 - 1e-12) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("a cube at 30 degrees: 24 vertices, flat faces") {
  const Mesh m = obj("cube.obj", 30);
  CHECK(m.triangle_count() == 12);
  CHECK(m.vertex_count() == 24);
  CHECK(all_flat(m));
}

TEST_CASE("a cube at 180 degrees: 8 smooth vertices pointing out of the corners") {
  const Mesh m = obj("cube.obj", 180);
  CHECK(m.vertex_count() == 8);
  CHECK_FALSE(all_flat(m));
  for (size_t i = 0; i < m.vertex_count(); ++i)  // area-weighted: outward, not exactly diagonal
    CHECK(dot(m.normals[i], normalize(m.positions[i])) > 0.9);
}

TEST_CASE("crease boundary: 90-degree edges are smooth at 90, hard just below") {
  CHECK(obj("cube.obj", 90).vertex_count() == 8);
  CHECK(obj("cube.obj", 89.9).vertex_count() == 24);
}

TEST_CASE("without a crease angle the loader's normals are today's (shared, area-weighted)") {
  Mesh m = obj("cube.obj", -1);
  CHECK(m.vertex_count() == 8);
  const Mesh smooth = crease_normals(m, 180);
  REQUIRE(smooth.vertex_count() == 8);
  // Every corner gets the same normal both ways.
  for (size_t t = 0; t < m.triangle_count(); ++t)
    for (size_t k = 0; k < 3; ++k) {
      const Vec3d& a = m.normals[m.triangles[t][k]];
      const Vec3d& b = smooth.normals[smooth.triangles[t][k]];
      CHECK(dot(a, b) > 1 - 1e-12);
    }
}

TEST_CASE("smoothing groups: sides smooth together, top its own group, bottom flat") {
  const Mesh m = obj("cube-groups.obj", 180);
  REQUIRE(m.smoothing.size() == m.triangle_count());
  CHECK(std::set<std::uint32_t>(m.smoothing.begin(), m.smoothing.end()) == std::set<std::uint32_t>{0, 1, 2});
  // Sides: 8 shared corners; top: 4; bottom: 4 (its two triangles are coplanar).
  CHECK(m.vertex_count() == 16);
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    const Vec3d f = unit_face_normal(m, m.triangles[t]);
    for (auto i : m.triangles[t]) {
      const Vec3d& n = m.normals[i];
      if (m.smoothing[t] == 1) {
        CHECK(std::fabs(n[1]) < 1e-12);  // the sides never lean towards the top or bottom
        CHECK(dot(n, f) < 1 - 1e-6);     // and are not flat
      } else {
        CHECK(dot(n, f) > 1 - 1e-12);  // top and bottom: their face normal
      }
    }
  }
}

TEST_CASE("procedural meshes are welded first: a cube's 24 vertices become 8 at 180 degrees") {
  MeshSpec s;
  s.kind = "cube";
  s.segments = 1;
  CHECK(build_mesh(s).vertex_count() == 24);
  CHECK(build_mesh(s, 180).vertex_count() == 8);
  CHECK(build_mesh(s, 30).vertex_count() == 24);
  s.kind = "sphere";
  s.segments = 32, s.rings = 16;
  const Mesh sphere = build_mesh(s, 30);  // 11-degree steps: smooth, no vertex split
  CHECK(sphere.vertex_count() == build_mesh(s).vertex_count());
}

TEST_CASE("scene files: objects[].crease_deg is optional, 0..180") {
  const std::string head =
      R"({"materials": {"m": {}}, "objects": [{"mesh": {"type": "cube"}, "material": "m")";
  CHECK(parse_scene(head + "}]}", "s.json").objects[0].crease_deg < 0);
  CHECK(parse_scene(head + R"(, "crease_deg": 45}]})", "s.json").objects[0].crease_deg == 45);
  CHECK_THROWS_AS(parse_scene(head + R"(, "crease_deg": 181}]})", "s.json"), InputError);
  CHECK_THROWS_AS(parse_scene(head + R"(, "crease_deg": -1}]})", "s.json"), InputError);
}
