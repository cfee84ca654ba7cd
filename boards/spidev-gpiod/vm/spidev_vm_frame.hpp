// boards/spidev-gpiod/vm/spidev_vm_frame.hpp - what driver.spidev_qemu's guest
// sends and its host side expects: the panel, the PL061 lines of the
// bit-banged SPI bus and the panel's control lines, and one partial frame.
//
// The frame is 240x240 RGB565 (big endian, as the panel takes it) where every
// pixel of the dirty rectangle differs from its neighbours, so a transposed,
// shifted or mis-split stream never compares equal.
#pragma once
#include <stdint.h>

#include <vector>

#include "fixel/display/bus.hpp"
#include "fixel/line_sink.hpp"

namespace fixel::boards::spidev_vm {

// PL061 (gpiochip0 of qemu -M virt) lines. 3 is the power key (gpio-keys).
constexpr int kSck = 0, kMosi = 1, kCs = 2, kDc = 4, kReset = 5, kBacklight = 6;
constexpr uint16_t kSize = 240;                           // st7789-240x240, rotation 0
constexpr display::Rect kDirty{88, 100, 64, 40};          // 5 120 pixel bytes
constexpr uint32_t kBufsiz = 1024;                        // spidev.bufsiz= on the kernel command line

inline uint16_t pixel565(uint32_t x, uint32_t y) {
  return static_cast<uint16_t>((((x * 5u + y) & 31u) << 11) | (((x ^ (y * 3u)) & 63u) << 5) | ((x + y * 7u) & 31u));
}

// The whole frame, line after line (stride = 480 bytes).
inline std::vector<uint8_t> frame_bytes() {
  std::vector<uint8_t> f(size_t{kSize} * kSize * 2);
  for (uint32_t y = 0; y < kSize; ++y)
    for (uint32_t x = 0; x < kSize; ++x) {
      const uint16_t v = pixel565(x, y);
      f[(y * kSize + x) * 2] = static_cast<uint8_t>(v >> 8);
      f[(y * kSize + x) * 2 + 1] = static_cast<uint8_t>(v & 0xFF);
    }
  return f;
}

// Pushes the frame into `sink` one line at a time. False when the sink refuses.
inline bool push(LineSink& sink, const std::vector<uint8_t>& f) {
  FrameInfo info;
  info.width = kSize;
  info.height = kSize;
  info.format = PixelFormat::rgb565_be;
  info.max_band_lines = 1;
  info.stride = size_t{kSize} * 2;
  if (!sink.begin_frame(info)) {
    sink.end_frame(false);
    return false;
  }
  for (uint16_t y = 0; y < kSize; ++y)
    if (!sink.write_lines(y, 1, f.data() + size_t{y} * info.stride)) {
      sink.end_frame(false);
      return false;
    }
  sink.end_frame(true);
  return true;
}

}  // namespace fixel::boards::spidev_vm
