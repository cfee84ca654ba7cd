// The animation, shared with the host check (tests/rp2040/): frame k turns the baked scene
// (scene/pico-torus.json) 30 degrees about Y and 60 + 30 k degrees about X, with the core's
// rotations (table sine, no float): model_k = Ry(30) * Rx(60 + 30 k) * model_baked.
#pragma once
#include "fixel/pico/turned_scene.hpp"
#include "scene_pico.hpp"
#include "scene_util.hpp"

namespace spin {
namespace S = fw::scenes::pico_scene;
inline constexpr uint32_t kSteps = 12;  // 30 degrees a step
inline fixel::Turn angle(uint32_t steps) { return fixel::Turn::ratio(1, kSteps) * (steps % kSteps); }
inline fixel::Mat4<fixel::Q16_16> turn(uint32_t k) {
  return fixel::compose(fixel::rotation_y(angle(1)), fixel::rotation_x(angle(2 + k)));
}
using Frame = fixel::pico::TurnedScene<S::kObjectCount>;
// One line a band (the DMA line buffers), room for 64 triangles on a row (none dropped).
inline fixel::RendererLimits limits() {
  return fw::scene_limits(S::kWidth, S::kHeight, S::kFormat, S::kObjectCount, S::kVertexCount, S::kTriangleCount, 64);
}
inline fixel::RenderTarget target() { return fw::scene_target(S::kWidth, S::kHeight, S::kFormat, S::kDither); }
}  // namespace spin
