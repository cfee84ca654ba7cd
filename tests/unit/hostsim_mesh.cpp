// Procedural meshes and the OBJ loader: counts, winding, normals, limits.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "fixel_catch.hpp"
#include "model/errors.hpp"
#include "model/mesh.hpp"
#include "model/view.hpp"
#include "src/core_mesh.hpp"

using namespace fixel::host;

namespace {
// Every non-degenerate face's geometric normal agrees with its vertex normals
// (counter-clockwise seen from outside), and every vertex normal is unit length.
void check_mesh(const Mesh& m) {
  REQUIRE(m.normals.size() == m.positions.size());
  for (const auto& n : m.normals) CHECK(std::fabs(dot(n, n) - 1) < 1e-9);
  long bad = 0;
  for (const auto& t : m.triangles) {
    for (auto i : t) REQUIRE(i < m.positions.size());
    const Vec3d fn =
        cross(minus(m.positions[t[1]], m.positions[t[0]]), minus(m.positions[t[2]], m.positions[t[0]]));
    if (dot(fn, fn) < 1e-20) continue;
    const Vec3d avg{m.normals[t[0]][0] + m.normals[t[1]][0] + m.normals[t[2]][0],
                    m.normals[t[0]][1] + m.normals[t[1]][1] + m.normals[t[2]][1],
                    m.normals[t[0]][2] + m.normals[t[1]][2] + m.normals[t[2]][2]};
    bad += dot(fn, avg) <= 0;
  }
  CHECK(bad == 0);
}

std::string write_tmp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() /
                 ("fixel-hostsim-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(p) << text;
  return p.string();
}

std::string obj_error(const std::string& text) {
  const std::string p = write_tmp("bad.obj", text);
  try {
    load_obj(p);
  } catch (const InputError& e) {
    std::remove(p.c_str());
    return e.what();
  }
  std::remove(p.c_str());
  return "";
}
}  // namespace

TEST_CASE("the S1 sphere has 2208 triangles and outward CCW winding") {
  const Mesh s = make_sphere(48, 24);
  CHECK(s.triangle_count() == 2208);
  CHECK(s.vertex_count() == 2 + 23 * 48);
  check_mesh(s);
  for (const auto& p : s.positions) CHECK(std::fabs(std::sqrt(dot(p, p)) - 1) < 1e-12);
}

TEST_CASE("torus, cube, plane and cylinder are closed-form and outward") {
  check_mesh(make_torus(24, 12, 1, 0.3));
  CHECK(make_torus(24, 12, 1, 0.3).triangle_count() == 2 * 24 * 12);
  check_mesh(make_cube(2, 3));
  CHECK(make_cube(2, 3).triangle_count() == 6 * 2 * 9);
  check_mesh(make_plane(4, 2));
  check_mesh(make_cylinder(16, 1, 2, true));
  CHECK(make_cylinder(16, 1, 2, true).triangle_count() == 4 * 16);
}

TEST_CASE("meshes past the limits are refused before allocation") {
  CHECK_THROWS_AS(make_sphere(1024, 1024), InputError);
  CHECK_THROWS_AS(check_mesh_limits(10, kMaxMeshTriangles + 1, "x"), InputError);
}

TEST_CASE("OBJ: polygons are triangulated and missing normals computed") {
  const std::string p = write_tmp("quad.obj",
                                  "# unit quad in z = 0, CCW seen from +z\n"
                                  "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const Mesh m = load_obj(p);
  std::remove(p.c_str());
  CHECK(m.triangle_count() == 2);
  CHECK(m.vertex_count() == 4);
  for (const auto& n : m.normals) CHECK(n[2] == Approx(1.0));
  check_mesh(m);
}

TEST_CASE("OBJ: normals from the file are used when every corner has one") {
  const std::string p =
      write_tmp("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 2\nf 1//1 2//1 3//1\n");
  const Mesh m = load_obj(p);
  std::remove(p.c_str());
  REQUIRE(m.normals.size() == 3);
  CHECK(m.normals[0][2] == Approx(1.0));  // normalised
}

TEST_CASE("OBJ: bad indices and NaN are reported with file:line") {
  CHECK(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n")
            .find(":4: vertex index \"4\" out of range") != std::string::npos);
  CHECK(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n").find(":4: vertex index \"0\"") !=
        std::string::npos);
  CHECK(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n").find(":4: vertex index \"-4\"") !=
        std::string::npos);
  CHECK(obj_error("v 0 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n")
            .find(":2: \"inf\" is not a finite number") != std::string::npos);
  CHECK(obj_error("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//2 2 3\n").find(":4: normal index \"2\"") !=
        std::string::npos);
  CHECK(obj_error("v 0 0 0\nv 1 0 0\nf 1 2\n").find(":3: a face needs at least 3 vertices") !=
        std::string::npos);
  CHECK(obj_error("v 0 0 0\n").find("no faces") != std::string::npos);
}

TEST_CASE("core mesh conversion uses the Q4.12 range and dequantises exactly") {
  const Mesh s = make_sphere(8, 4, 20.0);  // beyond Q4.12's [-8, 8): needs a scale
  const CoreMesh c = to_core_mesh(s, "s");
  CHECK(c.scale_log2 == 2);  // 20 / 4 = 5 in [4, 8)
  const Mesh d = dequantised(c);
  REQUIRE(d.positions.size() == s.positions.size());
  for (size_t i = 0; i < s.positions.size(); ++i)
    for (size_t k = 0; k < 3; ++k) {
      CHECK(std::fabs(d.positions[i][k] - s.positions[i][k]) <=
            4.0 / 8192 + 1e-12);  // half a Q4.12 step, scaled
      CHECK(std::fabs(d.normals[i][k] - s.normals[i][k]) <= 1.0 / 32768 + 1e-12);
    }
  CHECK(c.view().triangle_count == s.triangle_count());
}

TEST_CASE("OBJ: the validator and the parser agree on numbers") {
  // strtod reads these as numbers; tinyobjloader reads "0x1" as 0 and "1e" or "inf" otherwise.
  for (const char* bad : {"0x1", "0X1p3", "1e", "1.5f", "+", ".", "1..2", "0x"}) {
    INFO(bad);
    CHECK(obj_error(std::string("v 0 0 0\nv ") + bad + " 0 0\nv 0 1 0\nf 1 2 3\n")
              .find(std::string(":2: \"") + bad + "\" is not a decimal number") != std::string::npos);
  }
  // What both read alike is accepted with the same value.
  const std::string p = write_tmp("nums.obj", "v -.5 +1. 2e-1\nv 1E+0 0 0\nv 0 1 0\nf 1 2 3\n");
  const Mesh m = load_obj(p);
  std::remove(p.c_str());
  REQUIRE(m.positions.size() == 3);
  CHECK(m.positions[0][0] == Approx(-0.5));
  CHECK(m.positions[0][1] == Approx(1.0));
  CHECK(m.positions[0][2] == Approx(0.2));
  CHECK(m.positions[1][0] == Approx(1.0));
}

TEST_CASE("OBJ: CR-only line ends get a message that says so") {
  CHECK(obj_error("v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\r")
            .find(":1: line ends are CR only (classic Mac OS)") != std::string::npos);
  // CRLF is fine.
  const std::string p = write_tmp("crlf.obj", "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n");
  CHECK(load_obj(p).triangle_count() == 1);
  std::remove(p.c_str());
}
