// Shared helpers for the driver tests: test frames in any pixel format, the
// LineSink protocol driven exactly as the renderer drives it (bands in
// increasing y), and the rotation mapping image -> glass.
#pragma once
#include <cstdint>
#include <vector>

#include "fixel/line_sink.hpp"
#include "fixel/pixel_format.hpp"

namespace fixel::testing {

struct TestFrame {
  uint16_t w = 0, h = 0;
  PixelFormat format = PixelFormat::rgb565_be;
  size_t stride = 0;
  std::vector<uint8_t> bytes;
  const uint8_t* line(uint32_t y) const { return bytes.data() + y * stride; }
};

// A frame that tells every pixel apart where the format allows: red grows with x,
// green with y, blue is a hash of both (seeded), so a transposed, mirrored or
// shifted image never compares equal.
inline TestFrame gradient_frame(uint16_t w, uint16_t h, PixelFormat f, uint32_t seed = 1) {
  TestFrame t;
  t.w = w;
  t.h = h;
  t.format = f;
  t.stride = line_bytes(f, w) + 3;  // a stride wider than the line, as band buffers may have
  t.bytes.assign(t.stride * h, 0);
  std::vector<PixelRgb8> px(w);
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      const uint32_t hsh = (x * 2654435761u) ^ (y * 40503u) ^ (seed * 97u);
      px[x] = PixelRgb8{static_cast<uint8_t>(x * 255u / (w > 1 ? w - 1u : 1u)),
                        static_cast<uint8_t>(y * 255u / (h > 1 ? h - 1u : 1u)),
                        static_cast<uint8_t>(hsh >> 13)};
      if (f == PixelFormat::grey4 || f == PixelFormat::mono1) {
        const uint8_t g = static_cast<uint8_t>(((x + 2 * y) * 37u + (hsh >> 20)) & 0xFF);
        px[x] = PixelRgb8{g, g, g};
      }
    }
    pack_span(f, px.data(), w, t.bytes.data() + y * t.stride, 0, y, false);
  }
  return t;
}

// Runs one frame through a sink in bands of `band` lines. Returns the sink's verdicts.
inline bool push_frame(LineSink& sink, const TestFrame& t, uint16_t band = 1) {
  FrameInfo info;
  info.width = t.w;
  info.height = t.h;
  info.format = t.format;
  info.max_band_lines = band;
  info.stride = t.stride;
  if (!sink.begin_frame(info)) {
    sink.end_frame(false);
    return false;
  }
  for (uint32_t y = 0; y < t.h; y += band) {
    const uint16_t n = static_cast<uint16_t>(y + band > t.h ? t.h - y : band);
    if (!sink.write_lines(static_cast<uint16_t>(y), n, t.line(y))) {
      sink.end_frame(false);
      return false;
    }
  }
  sink.end_frame(true);
  return true;
}

// Where image pixel (x, y) lands on a glass of gw x gh for rotation r (clockwise).
struct GlassPos { uint32_t u, v; };
inline GlassPos rotate_to_glass(uint32_t x, uint32_t y, uint8_t r, uint32_t gw, uint32_t gh) {
  switch (r & 3u) {
    case 1: return {gw - 1 - y, x};
    case 2: return {gw - 1 - x, gh - 1 - y};
    case 3: return {y, gh - 1 - x};
    default: return {x, y};
  }
}

}  // namespace fixel::testing
