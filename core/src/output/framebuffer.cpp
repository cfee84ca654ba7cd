// FramebufferSink: copies finished lines into the caller's frame buffer.
#include "fixel/framebuffer.hpp"

namespace fixel {

bool FramebufferSink::begin_frame(const FrameInfo& info) noexcept {
  done_ = false;
  if (pixels_ == nullptr || info.width != width_ || info.height != height_ ||
      info.format != format_ || stride_ < line_bytes(format_, width_)) {
    return false;
  }
  src_stride_ = info.stride;
  return true;
}

bool FramebufferSink::write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept {
  if (uint32_t{y} + count > height_) return false;
  const size_t n = line_bytes(format_, width_);
  for (uint16_t i = 0; i < count; ++i) {
    const uint8_t* s = data + i * src_stride_;
    uint8_t* d = pixels_ + (uint32_t{y} + i) * stride_;
    __builtin_memcpy(d, s, n);
  }
  return true;
}

}  // namespace fixel
