// ChecksumSink: FNV-1a over every line, with an ordering check.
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
    mix(static_cast<uint8_t>(line_y & 0xFFu));
    mix(static_cast<uint8_t>(line_y >> 8));
    const uint8_t* p = data + i * info_.stride;
    for (size_t k = 0; k < n; ++k) mix(p[k]);
    ++lines_;
  }
  return true;
}

void ChecksumSink::end_frame(bool ok) noexcept { complete_ = ok && in_order_ && lines_ == info_.height; }

}  // namespace fixel
