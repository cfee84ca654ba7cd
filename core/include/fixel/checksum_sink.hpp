// A line sink that hashes what it receives (tests, firmware self-checks).
// Owns: ChecksumSink, a 32-bit FNV-1a over the words (y, then the line's bytes four at a
// time, little-endian, the last word zero-padded) of every line in order. A word at a time
// keeps the check cheap where it is part of a measured frame (firmware/bench); FNV's step is
// a bijection for each word, so a frame that differs in one word hashes differently.
#pragma once

#include "fixel/line_sink.hpp"

namespace fixel {

class ChecksumSink final : public LineSink {
 public:
  bool begin_frame(const FrameInfo& info) noexcept override;
  bool write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept override;
  void end_frame(bool ok) noexcept override;

  uint32_t hash() const noexcept { return hash_; }
  uint32_t lines() const noexcept { return lines_; }
  bool in_order() const noexcept { return in_order_; }  // every y came exactly once, in order
  bool complete() const noexcept { return complete_; }  // end_frame(true) after all lines

 private:
  void mix(uint32_t w) noexcept { hash_ = (hash_ ^ w) * 16777619u; }
  FrameInfo info_{};
  uint32_t hash_ = 2166136261u;
  uint32_t lines_ = 0;
  bool in_order_ = true;
  bool complete_ = false;
};

}  // namespace fixel
