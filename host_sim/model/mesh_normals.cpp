// See mesh_normals.hpp.
#include "model/mesh_normals.hpp"

#include <cmath>
#include <map>
#include <numeric>

namespace fixel::host {
namespace {

// Angles are compared with a small slack: the face normals of a planar quad's two
// triangles differ by rounding (about 1e-6 degrees), and a cube's 90-degree edges
// must stay smooth at exactly --crease 90.
constexpr double kSlackDeg = 1e-4;

Vec3d face_normal(const Mesh& m, const std::array<std::uint32_t, 3>& t) {
  const Vec3d& a = m.positions[t[0]];
  const Vec3d& b = m.positions[t[1]];
  const Vec3d& c = m.positions[t[2]];
  const Vec3d e1{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  // Twice the area long: summing these weights by area, as compute_normals does.
  return {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
}

double angle_deg(const Vec3d& a, const Vec3d& b) {
  const double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const double lb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  if (la == 0 || lb == 0) return 0;  // a degenerate triangle joins its neighbours (no weight)
  const double c = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (la * lb);
  return std::acos(std::max(-1.0, std::min(1.0, c))) * (180 / 3.14159265358979323846);
}

Vec3d unit_or_z(const Vec3d& v) {
  const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(l > 0)) return {0, 0, 1};
  return {v[0] / l, v[1] / l, v[2] / l};
}

std::uint32_t find(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

Mesh crease_normals(const Mesh& m, double crease_deg) {
  const size_t nt = m.triangles.size();
  // Weld: one id per distinct position.
  std::map<Vec3d, std::uint32_t> weld_of;
  std::vector<std::uint32_t> weld(m.positions.size());
  for (size_t i = 0; i < m.positions.size(); ++i)
    weld[i] = weld_of.emplace(m.positions[i], static_cast<std::uint32_t>(weld_of.size())).first->second;
  std::vector<Vec3d> fn(nt);
  for (size_t t = 0; t < nt; ++t) fn[t] = face_normal(m, m.triangles[t]);
  auto group = [&](size_t t) { return m.smoothing.empty() ? 1u : m.smoothing[t]; };

  // Corners (triangle * 3 + k) grouped by welded vertex.
  std::vector<std::vector<std::uint32_t>> corners(weld_of.size());
  for (size_t t = 0; t < nt; ++t)
    for (size_t k = 0; k < 3; ++k)
      corners[weld[m.triangles[t][k]]].push_back(static_cast<std::uint32_t>(t * 3 + k));

  // Union the corners of one welded vertex whose triangles share a smooth edge through it.
  std::vector<std::uint32_t> parent(nt * 3);
  std::iota(parent.begin(), parent.end(), 0u);
  for (const auto& cs : corners)
    for (size_t i = 0; i < cs.size(); ++i)
      for (size_t j = i + 1; j < cs.size(); ++j) {
        const size_t ti = cs[i] / 3, tj = cs[j] / 3;
        if (group(ti) != group(tj)) continue;
        const double limit = group(ti) == 0 ? 0 : crease_deg;
        if (angle_deg(fn[ti], fn[tj]) > limit + kSlackDeg) continue;
        // Share an edge: another welded vertex in common.
        int common = 0;
        for (auto a : m.triangles[ti])
          for (auto b : m.triangles[tj]) common += weld[a] == weld[b];
        if (common >= 2) parent[find(parent, cs[i])] = find(parent, cs[j]);
      }

  // One output vertex per neighbourhood, numbered in order of first use.
  Mesh out;
  out.smoothing = m.smoothing;
  out.triangles.resize(nt);
  std::map<std::uint32_t, std::uint32_t> vertex_of_root;
  std::vector<Vec3d> sum;
  for (size_t t = 0; t < nt; ++t)
    for (size_t k = 0; k < 3; ++k) {
      const std::uint32_t root = find(parent, static_cast<std::uint32_t>(t * 3 + k));
      auto it = vertex_of_root.find(root);
      if (it == vertex_of_root.end()) {
        it = vertex_of_root.emplace(root, static_cast<std::uint32_t>(out.positions.size())).first;
        out.positions.push_back(m.positions[m.triangles[t][k]]);
        sum.push_back({0, 0, 0});
      }
      out.triangles[t][k] = it->second;
      for (size_t c = 0; c < 3; ++c) sum[it->second][c] += fn[t][c];
    }
  out.normals.resize(sum.size());
  for (size_t i = 0; i < sum.size(); ++i) out.normals[i] = unit_or_z(sum[i]);
  return out;
}

}  // namespace fixel::host
