#include <cmath>

#include "model/errors.hpp"
#include "model/mesh.hpp"
#include "model/mesh_normals.hpp"

namespace fixel::host {
namespace {
constexpr double kPi = 3.14159265358979323846;

std::uint32_t u32(long v) {
  return static_cast<std::uint32_t>(v);
}

Vec3d unit(Vec3d v) {
  const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return l > 0 ? Vec3d{v[0] / l, v[1] / l, v[2] / l} : Vec3d{0, 0, 1};
}

// Adds a (segments+1)^2 grid spanning origin + u*s + v*t for s, t in [0, 1],
// facing `normal` (u x v must point along it for CCW winding).
void add_grid(Mesh& m, Vec3d origin, Vec3d u, Vec3d v, Vec3d normal, int segments) {
  const long base = static_cast<long>(m.positions.size());
  for (int j = 0; j <= segments; ++j)
    for (int i = 0; i <= segments; ++i) {
      const double s = static_cast<double>(i) / segments, t = static_cast<double>(j) / segments;
      m.positions.push_back({origin[0] + u[0] * s + v[0] * t, origin[1] + u[1] * s + v[1] * t,
                             origin[2] + u[2] * s + v[2] * t});
      m.normals.push_back(normal);
    }
  const long row = segments + 1;
  for (int j = 0; j < segments; ++j)
    for (int i = 0; i < segments; ++i) {
      const long a = base + j * row + i, b = a + 1, c = a + row, d = c + 1;
      m.triangles.push_back({u32(a), u32(b), u32(d)});
      m.triangles.push_back({u32(a), u32(d), u32(c)});
    }
}
}  // namespace

void check_mesh_limits(long vertices, long triangles, const std::string& what) {
  if (vertices > kMaxMeshVertices)
    throw InputError(what + ": " + std::to_string(vertices) + " vertices exceed the limit of " +
                     std::to_string(kMaxMeshVertices) + " (16-bit indices)");
  if (triangles > kMaxMeshTriangles)
    throw InputError(what + ": " + std::to_string(triangles) + " triangles exceed the limit of " +
                     std::to_string(kMaxMeshTriangles));
}

Mesh make_sphere(int segments, int rings, double radius) {
  const long nv = 2 + static_cast<long>(rings - 1) * segments, nt = 2L * segments * (rings - 1);
  check_mesh_limits(nv, nt,
                    "sphere(" + std::to_string(segments) + ", " + std::to_string(rings) + ")");
  Mesh m;
  m.positions.reserve(static_cast<size_t>(nv));
  m.normals.reserve(static_cast<size_t>(nv));
  m.triangles.reserve(static_cast<size_t>(nt));
  auto add = [&](Vec3d n) {
    m.normals.push_back(n);
    m.positions.push_back({n[0] * radius, n[1] * radius, n[2] * radius});
  };
  add({0, 1, 0});  // north pole = 0
  for (int r = 1; r < rings; ++r) {
    const double theta = kPi * r / rings;  // from +Y
    for (int s = 0; s < segments; ++s) {
      const double phi = 2 * kPi * s / segments;
      add({std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)});
    }
  }
  add({0, -1, 0});  // south pole = nv - 1
  auto ring = [&](int r, int s) {
    return u32(1 + static_cast<long>(r - 1) * segments + (s % segments));
  };
  for (int s = 0; s < segments; ++s) m.triangles.push_back({0, ring(1, s), ring(1, s + 1)});
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const auto a = ring(r, s), b = ring(r, s + 1), c = ring(r + 1, s), d = ring(r + 1, s + 1);
      m.triangles.push_back({a, c, d});
      m.triangles.push_back({a, d, b});
    }
  const auto south = u32(nv - 1);
  for (int s = 0; s < segments; ++s)
    m.triangles.push_back({south, ring(rings - 1, s + 1), ring(rings - 1, s)});
  return m;
}

Mesh make_torus(int segments, int rings, double radius, double minor) {
  const long nv = static_cast<long>(segments) * rings, nt = 2 * nv;
  check_mesh_limits(nv, nt, "torus");
  Mesh m;
  for (int s = 0; s < segments; ++s) {
    const double phi = 2 * kPi * s / segments;
    for (int r = 0; r < rings; ++r) {
      const double th = 2 * kPi * r / rings;
      const Vec3d n{std::cos(th) * std::sin(phi), std::sin(th), std::cos(th) * std::cos(phi)};
      m.normals.push_back(n);
      const double ring_r = radius + minor * std::cos(th);
      m.positions.push_back({ring_r * std::sin(phi), minor * std::sin(th), ring_r * std::cos(phi)});
    }
  }
  auto at = [&](int s, int r) {
    return u32(static_cast<long>(s % segments) * rings + (r % rings));
  };
  for (int s = 0; s < segments; ++s)
    for (int r = 0; r < rings; ++r) {
      const auto a = at(s, r), b = at(s + 1, r), c = at(s, r + 1), d = at(s + 1, r + 1);
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  return m;
}

Mesh make_cube(double size, int segments) {
  const long g = segments + 1;
  check_mesh_limits(6 * g * g, 12L * segments * segments, "cube");
  Mesh m;
  const double h = size / 2;
  // origin, u, v with u x v = outward normal
  add_grid(m, {-h, -h, h}, {size, 0, 0}, {0, size, 0}, {0, 0, 1}, segments);    // +Z
  add_grid(m, {h, -h, -h}, {-size, 0, 0}, {0, size, 0}, {0, 0, -1}, segments);  // -Z
  add_grid(m, {h, -h, h}, {0, 0, -size}, {0, size, 0}, {1, 0, 0}, segments);    // +X
  add_grid(m, {-h, -h, -h}, {0, 0, size}, {0, size, 0}, {-1, 0, 0}, segments);  // -X
  add_grid(m, {-h, h, h}, {size, 0, 0}, {0, 0, -size}, {0, 1, 0}, segments);    // +Y
  add_grid(m, {-h, -h, -h}, {size, 0, 0}, {0, 0, size}, {0, -1, 0}, segments);  // -Y
  return m;
}

Mesh make_plane(double size, int segments) {
  const long g = segments + 1;
  check_mesh_limits(g * g, 2L * segments * segments, "plane");
  Mesh m;
  const double h = size / 2;
  add_grid(m, {-h, 0, h}, {size, 0, 0}, {0, 0, -size}, {0, 1, 0}, segments);
  return m;
}

Mesh make_cylinder(int segments, double radius, double height, bool caps) {
  const long nv = 2L * segments + (caps ? 2L * (segments + 1) : 0);
  const long nt = 2L * segments + (caps ? 2L * segments : 0);
  check_mesh_limits(nv, nt, "cylinder");
  Mesh m;
  const double h = height / 2;
  for (int s = 0; s < segments; ++s) {
    const double phi = 2 * kPi * s / segments;
    const Vec3d n{std::sin(phi), 0, std::cos(phi)};
    for (double y : {-h, h}) {
      m.positions.push_back({radius * n[0], y, radius * n[2]});
      m.normals.push_back(n);
    }
  }
  for (int s = 0; s < segments; ++s) {
    const auto a = u32(2 * s), b = u32(2 * s + 1), c = u32(2 * ((s + 1) % segments)), d = c + 1;
    m.triangles.push_back({a, c, d});
    m.triangles.push_back({a, d, b});
  }
  if (caps) {
    for (double side : {1.0, -1.0}) {
      const auto centre = u32(static_cast<long>(m.positions.size()));
      m.positions.push_back({0, side * h, 0});
      m.normals.push_back({0, side, 0});
      for (int s = 0; s < segments; ++s) {
        const double phi = 2 * kPi * s / segments;
        m.positions.push_back({radius * std::sin(phi), side * h, radius * std::cos(phi)});
        m.normals.push_back({0, side, 0});
      }
      for (int s = 0; s < segments; ++s) {
        const auto a = centre + 1 + u32(s), b = centre + 1 + u32((s + 1) % segments);
        if (side > 0)
          m.triangles.push_back({centre, a, b});
        else
          m.triangles.push_back({centre, b, a});
      }
    }
  }
  return m;
}

void compute_normals(Mesh& m) {
  m.normals.assign(m.positions.size(), Vec3d{0, 0, 0});
  for (const auto& t : m.triangles) {
    const Vec3d& a = m.positions[t[0]];
    const Vec3d& b = m.positions[t[1]];
    const Vec3d& c = m.positions[t[2]];
    const Vec3d e1{b[0] - a[0], b[1] - a[1], b[2] - a[2]},
        e2{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    // The cross product's length is twice the area: summing it weights by area.
    const Vec3d n{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                  e1[0] * e2[1] - e1[1] * e2[0]};
    for (auto i : t)
      for (int k = 0; k < 3; ++k) m.normals[i][static_cast<size_t>(k)] += n[static_cast<size_t>(k)];
  }
  for (auto& n : m.normals) n = unit(n);  // a vertex on no (or only degenerate) triangle gets +Z
}

namespace {

Mesh build_plain(const MeshSpec& s) {
  if (s.kind == "sphere") return make_sphere(s.segments, s.rings, s.radius);
  if (s.kind == "torus") return make_torus(s.segments, s.rings, s.radius, s.minor_radius);
  if (s.kind == "cube") return make_cube(s.size, s.segments);
  if (s.kind == "plane") return make_plane(s.size, s.segments);
  if (s.kind == "cylinder") return make_cylinder(s.segments, s.radius, s.height, s.caps);
  if (s.kind == "obj") return load_obj(s.file);
  throw InputError("unknown mesh type " + s.kind);
}

}  // namespace

Mesh build_mesh(const MeshSpec& s, double crease_deg) {
  Mesh m = build_plain(s);
  if (crease_deg < 0 || m.normals_from_file) return m;
  return crease_normals(m, crease_deg);
}

}  // namespace fixel::host
