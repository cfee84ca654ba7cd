#include "reference/scene_ref.hpp"

#include <algorithm>
#include <cmath>

#include "reference/raster_ref.hpp"

namespace fixel::ref {
using host::cross;
using host::dot;
using host::identity;
using host::look_at;
using host::minus;
using host::model_matrix;
using host::mul;
using host::normalize;
using host::perspective;

namespace {

std::array<double, 4> apply(const Mat4d& m, const Vec3d& p, double w) {
  std::array<double, 4> r{};
  for (int row = 0; row < 4; ++row)
    r[static_cast<size_t>(row)] =
        m[static_cast<size_t>(row)] * p[0] + m[static_cast<size_t>(4 + row)] * p[1] +
        m[static_cast<size_t>(8 + row)] * p[2] + m[static_cast<size_t>(12 + row)] * w;
  return r;
}

// Inverse transpose of the upper 3x3 (normals under non-uniform scale), row-major 3x3.
std::array<double, 9> normal_matrix(const Mat4d& m) {
  auto a = [&](int r, int c) { return m[static_cast<size_t>(c * 4 + r)]; };
  const double c00 = a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1),
               c01 = a(1, 2) * a(2, 0) - a(1, 0) * a(2, 2),
               c02 = a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0);
  const double c10 = a(0, 2) * a(2, 1) - a(0, 1) * a(2, 2),
               c11 = a(0, 0) * a(2, 2) - a(0, 2) * a(2, 0),
               c12 = a(0, 1) * a(2, 0) - a(0, 0) * a(2, 1);
  const double c20 = a(0, 1) * a(1, 2) - a(0, 2) * a(1, 1),
               c21 = a(0, 2) * a(1, 0) - a(0, 0) * a(1, 2),
               c22 = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
  // The cofactor matrix is det * inverse transpose; the scale is irrelevant for normals.
  return {c00, c01, c02, c10, c11, c12, c20, c21, c22};
}

// A polygon vertex during clipping: clip-space position and weights over the
// source triangle's vertices (both linear along a clipped edge).
struct ClipVertex {
  std::array<double, 4> clip;
  std::array<double, 3> bary;
};

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, double t) {
  ClipVertex r;
  for (size_t k = 0; k < 4; ++k) r.clip[k] = a.clip[k] + (b.clip[k] - a.clip[k]) * t;
  for (size_t k = 0; k < 3; ++k) r.bary[k] = a.bary[k] + (b.bary[k] - a.bary[k]) * t;
  return r;
}

// Sutherland-Hodgman against one plane d(v) >= 0.
template <typename Dist>
std::vector<ClipVertex> clip_polygon(const std::vector<ClipVertex>& in, Dist d) {
  std::vector<ClipVertex> out;
  for (size_t i = 0; i < in.size(); ++i) {
    const ClipVertex& a = in[i];
    const ClipVertex& b = in[(i + 1) % in.size()];
    const double da = d(a), db = d(b);
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) out.push_back(lerp(a, b, da / (da - db)));
  }
  return out;
}

// Eye-space vertex attributes of one object.
struct ObjectVerts {
  std::vector<Vec3d> pos, normal;
  std::vector<Rgbd> colour;  // Gouraud: lit per vertex
};

ObjectVerts eye_vertices(const Mat4d& mv, const host::Mesh& mesh) {
  const auto nm = normal_matrix(mv);
  ObjectVerts o;
  o.pos.resize(mesh.positions.size());
  o.normal.resize(mesh.positions.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const auto e = apply(mv, mesh.positions[i], 1);
    const Vec3d& n = mesh.normals[i];
    o.pos[i] = {e[0], e[1], e[2]};
    o.normal[i] = normalize({nm[0] * n[0] + nm[1] * n[1] + nm[2] * n[2],
                             nm[3] * n[0] + nm[4] * n[1] + nm[5] * n[2],
                             nm[6] * n[0] + nm[7] * n[1] + nm[8] * n[2]});
  }
  return o;
}

Vec3d mix(const std::array<double, 3>& w, const Vec3d& a, const Vec3d& b, const Vec3d& c) {
  return {w[0] * a[0] + w[1] * b[0] + w[2] * c[0], w[0] * a[1] + w[1] * b[1] + w[2] * c[1],
          w[0] * a[2] + w[1] * b[2] + w[2] * c[2]};
}

// Per rasterised triangle: attributes of its three (possibly clipped) vertices.
struct TriAttr {
  std::array<Vec3d, 3> pos, normal;
  std::array<Rgbd, 3> colour;
  Rgbd flat;
  int object;
  host::ShadingSpec shading;
};

}  // namespace

GeometryPass geometry_pass(const host::SceneSpec& sc, const std::vector<const host::Mesh*>& meshes,
                           int sub) {
  const Mat4d view = look_at(sc.camera);
  const Mat4d proj = perspective(sc.camera, static_cast<double>(sc.width) / sc.height);
  const double scale = std::ldexp(1.0, sub);
  GeometryPass g;
  for (size_t oi = 0; oi < sc.objects.size(); ++oi) {
    const host::Object& ob = sc.objects[oi];
    const host::Mesh& mesh = *meshes[oi];
    const Mat4d mvp = mul(proj, mul(view, model_matrix(ob.transform)));
    std::vector<std::array<double, 4>> clip(mesh.positions.size());
    for (size_t i = 0; i < clip.size(); ++i) clip[i] = apply(mvp, mesh.positions[i], 1);
    for (size_t fi = 0; fi < mesh.triangles.size(); ++fi) {
      const auto& t = mesh.triangles[fi];
      ++g.triangles_in;
      std::vector<ClipVertex> poly{
          {clip[t[0]], {1, 0, 0}}, {clip[t[1]], {0, 1, 0}}, {clip[t[2]], {0, 0, 1}}};
      const bool inside = std::all_of(poly.begin(), poly.end(), [](const ClipVertex& v) {
        return v.clip[2] >= -v.clip[3] && v.clip[2] <= v.clip[3];
      });
      if (!inside) {
        poly = clip_polygon(
            poly, [](const ClipVertex& v) { return v.clip[2] + v.clip[3]; });  // near: w >= near
        poly = clip_polygon(
            poly, [](const ClipVertex& v) { return v.clip[3] - v.clip[2]; });  // far: w <= far
        if (poly.size() < 3) {
          ++g.triangles_culled;
          continue;
        }
        ++g.triangles_clipped;
      }
      std::vector<std::int64_t> sx(poly.size()), sy(poly.size());
      for (size_t k = 0; k < poly.size(); ++k) {
        const double iw = 1.0 / poly[k].clip[3];
        sx[k] = static_cast<std::int64_t>(
            std::floor((poly[k].clip[0] * iw + 1) * 0.5 * sc.width * scale + 0.5));
        sy[k] = static_cast<std::int64_t>(
            std::floor((1 - poly[k].clip[1] * iw) * 0.5 * sc.height * scale + 0.5));
      }
      bool drawn = false;
      for (size_t k = 1; k + 1 < poly.size(); ++k) {  // fan
        GeometryTri gt;
        gt.object = static_cast<int>(oi);
        gt.face = static_cast<std::uint32_t>(fi);
        const size_t idx[3] = {0, k, k + 1};
        for (size_t j = 0; j < 3; ++j) {
          gt.x[j] = sx[idx[j]];
          gt.y[j] = sy[idx[j]];
          gt.bary[j] = poly[idx[j]].bary;
        }
        ScreenTriangle st;
        for (size_t j = 0; j < 3; ++j) st.v[j].x = gt.x[j], st.v[j].y = gt.y[j];
        const std::int64_t area = signed_area2(st);
        // Front faces are counter-clockwise in NDC, i.e. negative area with y down.
        if (area == 0 || (ob.cull && area > 0)) continue;
        g.tris.push_back(gt);
        drawn = true;
      }
      if (drawn)
        ++g.triangles_drawn;
      else
        ++g.triangles_culled;
    }
  }
  return g;
}

RefFrame render_scene(const host::SceneSpec& sc, const std::vector<const host::Mesh*>& meshes, int sub,
                      const GeometryPass* geometry, LightingFn lighting) {
  const Mat4d view = look_at(sc.camera);
  if (!lighting) lighting = scene_lighting(sc, view);
  GeometryPass own;
  if (!geometry) {
    own = geometry_pass(sc, meshes, sub);
    geometry = &own;
  }
  RefFrame fr;
  fr.width = sc.width, fr.height = sc.height;
  fr.stats.triangles_in = geometry->triangles_in;
  fr.stats.triangles_culled = geometry->triangles_culled;
  fr.stats.triangles_clipped = geometry->triangles_clipped;
  fr.stats.triangles_drawn = geometry->triangles_drawn;

  // Eye-space attributes per object, lit per vertex for Gouraud.
  std::vector<ObjectVerts> verts(sc.objects.size());
  std::vector<bool> ready(sc.objects.size(), false);
  auto object_verts = [&](int oi) -> const ObjectVerts& {
    const size_t o = static_cast<size_t>(oi);
    if (!ready[o]) {
      const host::Object& ob = sc.objects[o];
      verts[o] = eye_vertices(mul(view, model_matrix(ob.transform)), *meshes[o]);
      verts[o].colour.assign(verts[o].pos.size(), Rgbd{0, 0, 0});
      if (ob.shading == host::ShadingSpec::gouraud) {
        const host::MaterialSpec& mat = sc.materials.at(ob.material);
        for (size_t i = 0; i < verts[o].pos.size(); ++i)
          verts[o].colour[i] = lighting(mat, verts[o].normal[i], verts[o].pos[i]);
      }
      ready[o] = true;
    }
    return verts[o];
  };

  std::vector<ScreenTriangle> tris;
  std::vector<TriAttr> attrs;
  tris.reserve(geometry->tris.size());
  attrs.reserve(geometry->tris.size());
  for (const GeometryTri& gt : geometry->tris) {
    const ObjectVerts& ov = object_verts(gt.object);
    const host::Object& ob = sc.objects[static_cast<size_t>(gt.object)];
    const auto& src = meshes[static_cast<size_t>(gt.object)]->triangles[gt.face];
    TriAttr at;
    at.object = gt.object;
    at.shading = ob.shading;
    at.flat = {0, 0, 0};
    const Vec3d &pa = ov.pos[src[0]], &pb = ov.pos[src[1]], &pc = ov.pos[src[2]];
    if (ob.shading == host::ShadingSpec::flat) {
      // Flat: the face's geometric normal, lit at the centroid.
      const Vec3d fn = normalize(cross(minus(pb, pa), minus(pc, pa)));
      at.flat =
          lighting(sc.materials.at(ob.material), fn, mix({1.0 / 3, 1.0 / 3, 1.0 / 3}, pa, pb, pc));
    }
    ScreenTriangle st;
    st.source = static_cast<std::int32_t>(attrs.size());
    for (size_t j = 0; j < 3; ++j) {
      const auto& w = gt.bary[j];
      at.pos[j] = mix(w, pa, pb, pc);
      at.normal[j] = mix(w, ov.normal[src[0]], ov.normal[src[1]], ov.normal[src[2]]);
      at.colour[j] = mix(w, ov.colour[src[0]], ov.colour[src[1]], ov.colour[src[2]]);
      st.v[j].x = gt.x[j];
      st.v[j].y = gt.y[j];
      st.v[j].inv_w = 1.0 / std::max(-at.pos[j][2], 1e-300);  // w = -z_eye
    }
    attrs.push_back(at);
    tris.push_back(st);
  }

  const auto frags = rasterize(tris, sc.width, sc.height, sub);
  const size_t n = frags.size();
  fr.colour.assign(n, sc.background);
  fr.covered.assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    const Fragment& f = frags[i];
    if (f.tri < 0) continue;
    ++fr.stats.pixels_covered;
    ++fr.stats.pixels_shaded;
    fr.covered[i] = 1;
    const TriAttr& at = attrs[static_cast<size_t>(tris[static_cast<size_t>(f.tri)].source)];
    const auto& w = f.weight;
    switch (at.shading) {
      case host::ShadingSpec::flat:
        fr.colour[i] = at.flat;
        break;
      case host::ShadingSpec::gouraud:
        fr.colour[i] = mix(w, at.colour[0], at.colour[1], at.colour[2]);
        break;
      case host::ShadingSpec::phong:
        fr.colour[i] =
            lighting(sc.materials.at(sc.objects[static_cast<size_t>(at.object)].material),
                     normalize(mix(w, at.normal[0], at.normal[1], at.normal[2])),
                     mix(w, at.pos[0], at.pos[1], at.pos[2]));
        break;
    }
  }
  return fr;
}

}  // namespace fixel::ref
