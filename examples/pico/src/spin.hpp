// The animation and the renderer settings of the Pico example, shared by the firmware
// (main.cpp) and by the host check that renders the same frames (tests/rp2040/).
// Header-only and freestanding like core/: no float, no heap.
//
// Frame k turns the baked scene's object (FIXEL_PICO_SCENE, baked by fixel-scenegen into
// scene_pico.hpp) about the model's X axis by 30 degrees per frame, starting at 60, after
// a fixed 30-degree turn about Y: model_k = Ry(30) * Rx(60 + 30 k) * model_baked. The
// rotations are the core's (fixel/transform.hpp: table sine, no float on the device), the
// angles exact twelfths of a turn (fixel/turn.hpp), the products the core's compose().
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "fixel/renderer.hpp"
#include "fixel/transform.hpp"
#include "scene_pico.hpp"
#include "scene_util.hpp"

namespace fixel_pico {

namespace S = fw::scenes::pico_scene;
static_assert(S::kWidth == 240 && S::kHeight == 240, "the example drives a 240x240 ST7789");
static_assert(S::kFormat == fixel::PixelFormat::rgb565_be, "the ST7789 takes RGB565, high byte first");

inline constexpr uint32_t kSpinSteps = 12;  // 30 degrees a step, 12 steps a turn
inline constexpr uint32_t kTiltStep = 1;    // the fixed turn about Y: 30 degrees
inline constexpr uint32_t kFirstStep = 2;   // frame 0 turns 60 degrees about X

inline constexpr fixel::Turn kSpinStep = fixel::Turn::ratio(1, kSpinSteps);  // rounded to 2^-32 turn

// `steps` steps of 30 degrees, modulo a turn.
inline fixel::Turn spin_angle(uint32_t steps) { return kSpinStep * (steps % kSpinSteps); }

// One frame's scene: the baked scene with every object's model matrix turned.
struct SpinFrame {
  fixel::SceneObject objects[S::kObjectCount];
  fixel::Scene scene;
};

inline void make_frame(uint32_t frame, SpinFrame& out) {
  const auto spin =
      fixel::compose(fixel::rotation_y(spin_angle(kTiltStep)), fixel::rotation_x(spin_angle(kFirstStep + frame)));
  for (int i = 0; i < S::kObjectCount; ++i) {
    out.objects[i] = S::kObjects[i];
    out.objects[i].model = fixel::compose(spin, S::kObjects[i].model);
  }
  out.scene = S::kScene;
  out.scene.objects = out.objects;
}

// Renderer settings (firmware/common/scene_util.hpp, as the QEMU apps use them): one line
// per band (the bus copies it into a DMA buffer), enough active slots for the baked scene
// (the stats' capacity_dropped must stay 0).
inline constexpr uint16_t kMaxActive = 64;

inline fixel::RendererLimits limits() {
  return fw::scene_limits(S::kWidth, S::kHeight, S::kFormat, static_cast<uint16_t>(S::kObjectCount),
                          S::kVertexCount, S::kTriangleCount, kMaxActive);
}

inline fixel::RenderTarget target() { return fw::scene_target(S::kWidth, S::kHeight, S::kFormat, S::kDither); }

}  // namespace fixel_pico
