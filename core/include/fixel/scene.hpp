// The scene as the fixed-point core renders it (all values fixed point; host code converts
// from its double scene description). Owns: Shading, SceneObject and Scene. Materials,
// lights and the illumination model are lighting.hpp's (Material, LightingEnv).
//
// Conventions: the camera (camera.hpp) maps world to eye space; object models map model to
// world space; each light of Scene::lighting is given in eye space (the default) or in world
// space (Light::space = LightSpace::world: the renderer moves it into eye space with
// camera.view once per frame, light_space.hpp); directions point toward the light. view_dir
// is in eye space, (0, 0, 1) for the usual infinite viewer. Normals for lighting are eye-space
// unit vectors.
#pragma once

#include <stdint.h>

#include "fixel/camera.hpp"
#include "fixel/lighting.hpp"
#include "fixel/mesh.hpp"
#include "fixel/pixel_format.hpp"

namespace fixel {

enum class Shading : uint8_t {
  flat,     // one colour per face: the model at the face centroid with the face normal
  gouraud,  // the model at each vertex, colours interpolated
  phong,    // the normal interpolated, renormalised, the model at each pixel
};

// Is the mode compiled into this build (fixel/config.hpp)?
constexpr bool shading_compiled_in(Shading s) noexcept {
  return s == Shading::flat ? config::kShadingFlat
                            : s == Shading::gouraud ? config::kShadingGouraud : config::kShadingPhong;
}

struct SceneObject {
  const Mesh* mesh = nullptr;
  Mat4<Q16_16> model = Mat4<Q16_16>::identity();  // model -> world (rows 0..2, affine)
  const Material* material = nullptr;             // required
  Shading shading = Shading::phong;
  bool cull_backfaces = true;
};

struct Scene {
  const SceneObject* objects = nullptr;
  uint16_t object_count = 0;
  Camera camera;
  LightingEnv lighting{};  // eye space
  PixelRgb8 background{0, 0, 0};
};

}  // namespace fixel
