// Area-weighted vertex normals (mesh.hpp).
#include "fixel/mesh.hpp"

#include "fixel/rsqrt.hpp"

namespace fixel {

uint32_t compute_vertex_normals(const Mesh& mesh, MeshNormal* out, int64_t* scratch) noexcept {
  const uint32_t nv = mesh.vertex_count;
  for (uint32_t i = 0; i < 3 * nv; ++i) scratch[i] = 0;
  for (uint32_t t = 0; t < mesh.triangle_count; ++t) {
    const MeshTriangle& tri = mesh.triangles[t];
    if (tri.v[0] >= nv || tri.v[1] >= nv || tri.v[2] >= nv) continue;
    const MeshPosition& a = mesh.positions[tri.v[0]];
    const MeshPosition& b = mesh.positions[tri.v[1]];
    const MeshPosition& c = mesh.positions[tri.v[2]];
    // Edges in Q4.12 fit int32 (|d| < 2^17); the cross product (Q24) is twice the area.
    const int32_t ux = b.x.raw - a.x.raw, uy = b.y.raw - a.y.raw, uz = b.z.raw - a.z.raw;
    const int32_t vx = c.x.raw - a.x.raw, vy = c.y.raw - a.y.raw, vz = c.z.raw - a.z.raw;
    const int64_t n[3] = {int64_t{uy} * vz - int64_t{uz} * vy, int64_t{uz} * vx - int64_t{ux} * vz,
                          int64_t{ux} * vy - int64_t{uy} * vx};
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) scratch[3 * tri.v[k] + j] += n[j];
  }
  uint32_t zero = 0;
  for (uint32_t i = 0; i < nv; ++i) {
    const int64_t* s = scratch + 3 * i;
    int64_t big = 0;
    for (int j = 0; j < 3; ++j) {
      const int64_t m = s[j] < 0 ? -s[j] : s[j];
      if (m > big) big = m;
    }
    if (big == 0) {
      out[i] = {Q1_15::zero(), Q1_15::zero(), Q1_15::zero()};
      ++zero;
      continue;
    }
    const Vec3<Q2_30> u = normalize_wide(s, big);
    out[i] = {u.x.to<Q1_15>(), u.y.to<Q1_15>(), u.z.to<Q1_15>()};
  }
  return zero;
}

}  // namespace fixel
