// Helpers the scene apps and their host-side checks share (header-only,
// freestanding): the renderer limits and target an app uses. Shading
// overrides come with the generated data (scene_with(mode), in flash). The
// QEMU tests (tests/qemu/) call the same functions with the same generated
// data, so firmware and host render the same input with the same settings,
// and must produce the same bytes.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "fixel/renderer.hpp"

namespace fw {

// Limits for one scene on one target. max_active bounds the triangles that
// overlap one row (137 bytes each); the stats' capacity_dropped must stay 0.
inline fixel::RendererLimits scene_limits(uint16_t width, uint16_t height, fixel::PixelFormat format,
                                          uint16_t objects, uint32_t vertices, uint32_t triangles,
                                          uint16_t max_active) {
  fixel::RendererLimits l;
  l.max_objects = objects;
  l.max_width = width;
  l.max_height = height;
  l.max_band_lines = 1;
  const uint32_t bpp = fixel::bits_per_pixel(format);
  l.max_bytes_per_pixel = static_cast<uint8_t>(bpp < 8 ? 1 : bpp / 8);
  l.max_vertices = vertices;
  l.max_triangles = triangles;
  l.max_active = max_active;
  return l;
}

inline fixel::RenderTarget scene_target(uint16_t width, uint16_t height, fixel::PixelFormat format, bool dither) {
  fixel::RenderTarget t;
  t.width = width;
  t.height = height;
  t.format = format;
  t.dither = dither;
  t.band_lines = 1;
  t.affine = false;
  return t;
}

}  // namespace fw
