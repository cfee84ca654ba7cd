// A memory frame buffer as a line sink: the full-frame target for frame-buffer displays
// (PL110, fbdev, tests). Owns: FramebufferSink, which copies every finished line into a
// caller-provided buffer of height * stride bytes (no heap).
#pragma once

#include "fixel/line_sink.hpp"

namespace fixel {

class FramebufferSink final : public LineSink {
 public:
  // `pixels` holds `height` lines of `stride` bytes (stride >= line_bytes(format, width)).
  // Frames whose width, height or format differ from these are refused.
  FramebufferSink(uint8_t* pixels, uint16_t width, uint16_t height, PixelFormat format,
                  size_t stride) noexcept
      : pixels_(pixels), width_(width), height_(height), format_(format), stride_(stride) {}

  bool begin_frame(const FrameInfo& info) noexcept override;
  bool write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept override;
  void end_frame(bool ok) noexcept override { done_ = ok; }

  const uint8_t* line(uint16_t y) const noexcept { return pixels_ + y * stride_; }
  uint16_t width() const noexcept { return width_; }
  uint16_t height() const noexcept { return height_; }
  PixelFormat format() const noexcept { return format_; }
  size_t stride() const noexcept { return stride_; }
  bool done() const noexcept { return done_; }  // last frame completed

 private:
  uint8_t* pixels_;
  uint16_t width_;
  uint16_t height_;
  PixelFormat format_;
  size_t stride_;
  size_t src_stride_ = 0;
  bool done_ = false;
};

}  // namespace fixel
