#include "src/core_mesh.hpp"

#include <cmath>

#include "model/errors.hpp"
#include "model/fixed_convert.hpp"

namespace fixel::host {

fixel::Mesh CoreMesh::view() const {
  fixel::Mesh m;
  m.positions = positions.data();
  m.normals = normals.empty() ? nullptr : normals.data();
  m.triangles = triangles.data();
  m.vertex_count = static_cast<std::uint16_t>(positions.size());
  m.triangle_count = static_cast<std::uint32_t>(triangles.size());
  return m;
}

CoreMesh to_core_mesh(const Mesh& m, const std::string& what) {
  if (m.positions.size() > static_cast<size_t>(kMaxMeshVertices))
    throw InputError(what + ": " + std::to_string(m.positions.size()) +
                     " vertices exceed the core's 16-bit indices");
  double biggest = 0;
  for (const auto& p : m.positions)
    for (double v : p) {
      if (!std::isfinite(v)) throw InputError(what + ": non-finite vertex coordinate");
      biggest = std::max(biggest, std::fabs(v));
    }
  CoreMesh c;
  // biggest / 2^k in [4, 8): the full Q4.12 range, never past it.
  c.scale_log2 = biggest > 0 ? static_cast<int>(std::floor(std::log2(biggest))) - 2 : 0;
  const double inv = std::ldexp(1.0, -c.scale_log2);
  c.positions.resize(m.positions.size());
  for (size_t i = 0; i < m.positions.size(); ++i) {
    const auto& p = m.positions[i];
    (void)fixel::to_fixed(p[0] * inv, p[1] * inv, p[2] * inv,
                          c.positions[i]);  // saturates at 8 - 2^-12
  }
  c.normals.resize(m.normals.size());
  for (size_t i = 0; i < m.normals.size(); ++i) {
    const auto& n = m.normals[i];
    (void)fixel::to_fixed(n[0], n[1], n[2], c.normals[i]);  // 1.0 saturates to 32767/32768
  }
  c.triangles.resize(m.triangles.size());
  for (size_t i = 0; i < m.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k)
      c.triangles[i].v[k] = static_cast<std::uint16_t>(m.triangles[i][static_cast<size_t>(k)]);
  return c;
}

Mesh dequantised(const CoreMesh& c) {
  Mesh m;
  const double s = std::ldexp(1.0, c.scale_log2);
  for (const auto& p : c.positions)
    m.positions.push_back(
        {fixel::to_double(p.x) * s, fixel::to_double(p.y) * s, fixel::to_double(p.z) * s});
  for (const auto& n : c.normals)
    m.normals.push_back({fixel::to_double(n.x), fixel::to_double(n.y), fixel::to_double(n.z)});
  for (const auto& t : c.triangles) m.triangles.push_back({t.v[0], t.v[1], t.v[2]});
  return m;
}

}  // namespace fixel::host
