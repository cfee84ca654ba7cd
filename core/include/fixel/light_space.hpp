// fixel/light_space.hpp: lights given in world space, moved into eye space once per frame.
//
// Owns: light_to_eye / move_lights_to_eye / lights_to_eye (the transform of lights by the
// camera's view) and render_with_eye_lights, the renderer's hook: Renderer::render() hands a
// scene with any LightSpace::world light to it, which renders a copy of the scene whose lights
// are all in eye space. The copy is on this function's stack (632 bytes on Cortex-M0 -Os,
// sizeof(Scene) = 596, measured with -fstack-usage), only for such scenes; a scene of
// eye-space lights renders as before, bit for bit, with no extra stack.
//
// Transform (view = Camera::view, world -> eye, rows 0..2 affine, Q16.16):
//   direction (directional light; spot axis): normalize(V3 d), V3 the view's linear part,
//     the product exact and rounded once to Q2.30, then rsqrt.hpp's normalize;
//   position (point, spot): view (x, y, z, 1), exact and rounded once to Q16.16.
// Bound against the same transform in double on the same inputs (tests/unit/light_space.cpp):
//   direction components <= 2^-24, position components <= 2^-17.
#pragma once

#include "fixel/lighting.hpp"
#include "fixel/mat.hpp"

namespace fixel {

class Renderer;
class LineSink;
struct RenderTarget;
struct RenderStats;
struct Scene;

// One light in eye space (a LightSpace::eye light is returned as it is).
Light light_to_eye(const Light& l, const Mat4<Q16_16>& view) noexcept;
// Every light of env in eye space; the rest of env unchanged (in place, or as a copy).
void move_lights_to_eye(LightingEnv& env, const Mat4<Q16_16>& view) noexcept;
LightingEnv lights_to_eye(const LightingEnv& env, const Mat4<Q16_16>& view) noexcept;
// The index of the first of env's first light_count lights given in world space, -1 if none.
int first_world_light(const LightingEnv& env) noexcept;
// Whether any of env's first light_count lights is given in world space.
inline bool has_world_lights(const LightingEnv& env) noexcept { return first_world_light(env) >= 0; }

// r.render() of the scene with its lights moved into eye space (the same frame and stats as
// rendering that scene directly).
bool render_with_eye_lights(Renderer& r, const Scene& scene, const RenderTarget& target, LineSink& sink,
                            RenderStats* stats) noexcept;

}  // namespace fixel
