// A line sink that drops every line: the timed frames of the benchmark and the scene
// runner go here, so that the count is the renderer's alone (the transport is not its cost).
#pragma once
#include "fixel/line_sink.hpp"

namespace fw {
class DropSink final : public fixel::LineSink {
 public:
  bool begin_frame(const fixel::FrameInfo&) noexcept override { return true; }
  bool write_lines(uint16_t, uint16_t, const uint8_t*) noexcept override { return true; }
  void end_frame(bool) noexcept override {}
};
}  // namespace fw
