// ChecksumSink: FNV-1a over the words of every line, with an ordering check.
#include "fixel/checksum_sink.hpp"

namespace fixel {

bool ChecksumSink::begin_frame(const FrameInfo& info) noexcept {
  info_ = info;
  hash_ = 2166136261u;
  lines_ = 0;
  in_order_ = true;
  complete_ = false;
  return true;
}

bool ChecksumSink::write_lines(uint16_t y, uint16_t count, const uint8_t* data) noexcept {
  const size_t n = line_bytes(info_.format, info_.width);
  for (uint16_t i = 0; i < count; ++i) {
    const uint32_t line_y = uint32_t{y} + i;
    if (line_y != lines_) in_order_ = false;
    mix(line_y);
    const uint8_t* p = data + i * info_.stride;
    size_t k = 0;
    for (; k + 4 <= n; k += 4)
      mix(uint32_t{p[k]} | uint32_t{p[k + 1]} << 8 | uint32_t{p[k + 2]} << 16 | uint32_t{p[k + 3]} << 24);
    if (k < n) {
      uint32_t tail = 0;
      for (int s = 0; k < n; ++k, s += 8) tail |= uint32_t{p[k]} << s;
      mix(tail);
    }
    ++lines_;
  }
  return true;
}

void ChecksumSink::end_frame(bool ok) noexcept { complete_ = ok && in_order_ && lines_ == info_.height; }

}  // namespace fixel
