// World-space lights moved into eye space (light_space.hpp).
#include "fixel/light_space.hpp"

#include "fixel/renderer.hpp"

namespace fixel {

Light light_to_eye(const Light& l, const Mat4<Q16_16>& view) noexcept {
  if (l.space == LightSpace::eye) return l;
  Light e = l;
  e.space = LightSpace::eye;
  if (l.type != LightType::point) e.direction = normalize(mul<Q2_30>(view.linear(), l.direction));
  if (l.type != LightType::directional) e.position = transform_point<Q16_16>(view, l.position);
  return e;
}

void move_lights_to_eye(LightingEnv& env, const Mat4<Q16_16>& view) noexcept {
  const int n = env.light_count < kMaxLights ? env.light_count : kMaxLights;
  for (int i = 0; i < n; ++i) env.lights[i] = light_to_eye(env.lights[i], view);
}

LightingEnv lights_to_eye(const LightingEnv& env, const Mat4<Q16_16>& view) noexcept {
  LightingEnv e = env;
  move_lights_to_eye(e, view);
  return e;
}

int first_world_light(const LightingEnv& env) noexcept {
  const int n = env.light_count < kMaxLights ? env.light_count : kMaxLights;
  for (int i = 0; i < n; ++i)
    if (env.lights[i].space == LightSpace::world) return i;
  return -1;
}

bool render_with_eye_lights(Renderer& r, const Scene& scene, const RenderTarget& target, LineSink& sink,
                            RenderStats* stats) noexcept {
  Scene eye = scene;  // in place: one copy of the scene on the stack
  move_lights_to_eye(eye.lighting, scene.camera.view);
  return r.render(eye, target, sink, stats);
}

}  // namespace fixel
