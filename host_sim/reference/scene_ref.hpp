// The double-precision reference renderer for whole scenes (host only).
// Owns: the reference geometry pipeline (model/view/projection in double,
// near/far clipping in homogeneous clip space, viewport, snapping), shading
// per mode (flat, Gouraud, Phong, perspective-correct), and the per-pixel
// evaluation through a lighting function (h1's lighting_ref, bound in
// lighting_bind.cpp). Visibility and the fill rule are raster_ref's.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "model/mesh.hpp"
#include "model/scene.hpp"
#include "model/view.hpp"
#include "reference/lighting_ref.hpp"

namespace fixel::ref {

using host::Mat4d;
using host::Rgbd;
using host::Vec3d;

// Lighting in eye space: material, unit normal N, eye-space position P.
// Returns linear RGB, clamped to [0, 1] per channel.
using LightingFn = std::function<Rgbd(const host::MaterialSpec&, const Vec3d& n, const Vec3d& p)>;

// Builds the scene's lighting function (lights moved into eye space, viewer
// infinite or local as the scene says) on top of h1's lighting_ref.
LightingFn scene_lighting(const host::SceneSpec& scene, const Mat4d& view);
// The conversions scene_lighting uses (lights into eye space by `view`).
RefMaterial ref_material(const host::MaterialSpec& m);
RefEnv ref_environment(const host::SceneSpec& scene, const Mat4d& view);

// One rasterised triangle as a geometry pass reports it: the source triangle
// (object, face), its snapped screen vertices (1/2^subpixel_bits pixel, y down),
// and for each of them its weights over the source triangle's three vertices
// (1,0,0 / 0,1,0 / 0,0,1 unless clipping made a new vertex).
struct GeometryTri {
  int object = 0;
  std::uint32_t face = 0;
  std::array<std::int64_t, 3> x{}, y{};
  std::array<std::array<double, 3>, 3> bary{};
};

// The reference's own geometry pass, in double: transform, back-face culling on
// the snapped area, near/far clipping in clip space, snapping (round half up).
struct GeometryPass {
  std::vector<GeometryTri> tris;
  long triangles_in = 0, triangles_culled = 0, triangles_clipped = 0, triangles_drawn = 0;
};
GeometryPass geometry_pass(const host::SceneSpec& scene, const std::vector<const host::Mesh*>& meshes,
                           int subpixel_bits);

struct RefStats {
  long triangles_in = 0, triangles_culled = 0, triangles_clipped = 0, triangles_drawn = 0;
  long pixels_covered = 0, pixels_shaded = 0;
};

struct RefFrame {
  int width = 0, height = 0;
  std::vector<Rgbd> colour;           // per pixel, linear [0, 1]; background where uncovered
  std::vector<std::uint8_t> covered;  // per pixel
  RefStats stats;
};

// Renders the scene; meshes[i] belongs to scene.objects[i]. `subpixel_bits`
// is the core's snapping grid. `geometry`: the triangles to rasterise (the
// core's snapped positions, so that coverage is identical by construction);
// nullptr runs the reference's own geometry_pass. Everything after coverage
// (depth, interpolation, lighting) is double. `lighting` defaults to
// scene_lighting().
RefFrame render_scene(const host::SceneSpec& scene, const std::vector<const host::Mesh*>& meshes,
                      int subpixel_bits, const GeometryPass* geometry = nullptr,
                      LightingFn lighting = nullptr);

}  // namespace fixel::ref
