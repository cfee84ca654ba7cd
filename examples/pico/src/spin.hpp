// The animation and the renderer settings of the Pico example, shared by the firmware
// (main.cpp) and by the host check that renders the same frames (tests/rp2040/).
// Header-only and freestanding like core/: no float, no heap.
//
// Frame k turns the baked scene's object (FIXEL_PICO_SCENE, baked by fixel-scenegen into
// scene_pico.hpp) about the model's X axis by 30 degrees per frame, starting at 60, after
// a fixed 30-degree turn about Y: model_k = Ry(30) * Rx(60 + 30 k) * model_baked. The
// angles come from a table of Q16.16 cosines and sines (every multiple of 30 degrees), so
// the device needs no trigonometry; the matrix products are the core's Q16.16 mul().
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "fixel/mat.hpp"
#include "fixel/renderer.hpp"
#include "scene_pico.hpp"
#include "scene_util.hpp"

namespace fixel_pico {

namespace S = fw::scenes::pico_scene;
static_assert(S::kWidth == 240 && S::kHeight == 240, "the example drives a 240x240 ST7789");
static_assert(S::kFormat == fixel::PixelFormat::rgb565_be, "the ST7789 takes RGB565, high byte first");

// cos and sin of k * 30 degrees, Q16.16, rounded to nearest (the host check recomputes them).
struct CosSinQ16 {
  int32_t cos_q16, sin_q16;
};
inline constexpr uint32_t kSpinSteps = 12;
inline constexpr CosSinQ16 kSpinQ16[kSpinSteps] = {
    {65536, 0},       {56756, 32768},   {32768, 56756},   {0, 65536},
    {-32768, 56756},  {-56756, 32768},  {-65536, 0},      {-56756, -32768},
    {-32768, -56756}, {0, -65536},      {32768, -56756},  {56756, -32768},
};
inline constexpr uint32_t kTiltStep = 1;   // the fixed turn about Y: 30 degrees
inline constexpr uint32_t kFirstStep = 2;  // frame 0 turns 60 degrees about X

// The rotation by `a` that turns axis i toward axis j: (1, 2) about X, (2, 0) about Y.
inline fixel::Mat4<fixel::Q16_16> rotation(int i, int j, CosSinQ16 a) {
  auto m = fixel::Mat4<fixel::Q16_16>::identity();
  m.m[i][i] = m.m[j][j] = fixel::Q16_16::from_raw(a.cos_q16);
  m.m[j][i] = fixel::Q16_16::from_raw(a.sin_q16);
  m.m[i][j] = fixel::Q16_16::from_raw(-a.sin_q16);
  return m;
}

// One frame's scene: the baked scene with every object's model matrix turned.
struct SpinFrame {
  fixel::SceneObject objects[S::kObjectCount];
  fixel::Scene scene;
};

inline void make_frame(uint32_t frame, SpinFrame& out) {
  const auto spin = fixel::mul<fixel::Q16_16>(rotation(2, 0, kSpinQ16[kTiltStep]),
                                               rotation(1, 2, kSpinQ16[(kFirstStep + frame) % kSpinSteps]));
  for (int i = 0; i < S::kObjectCount; ++i) {
    out.objects[i] = S::kObjects[i];
    out.objects[i].model = fixel::mul<fixel::Q16_16>(spin, S::kObjects[i].model);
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
