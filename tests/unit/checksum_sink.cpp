// ChecksumSink: one changed byte anywhere in a frame (also in a zero-padded last word)
// changes the hash; the order and completeness checks.
#include <vector>

#include "fixel/checksum_sink.hpp"
#include "fixel_catch.hpp"

using namespace fixel;

namespace {
uint32_t hash_of(const std::vector<uint8_t>& frame, PixelFormat f, uint16_t w, uint16_t h, bool* ok) {
  ChecksumSink s;
  FrameInfo info;
  info.width = w;
  info.height = h;
  info.format = f;
  info.stride = line_bytes(f, w);
  s.begin_frame(info);
  for (uint16_t y = 0; y < h; ++y) s.write_lines(y, 1, frame.data() + y * info.stride);
  s.end_frame(true);
  *ok = s.complete() && s.in_order() && s.lines() == h;
  return s.hash();
}
}  // namespace

TEST_CASE("ChecksumSink: every single-byte change changes the hash") {
  // RGB888 at width 5: 15 bytes a line, so every line ends in a padded word.
  const uint16_t w = 5, h = 3;
  std::vector<uint8_t> frame(15 * h);
  for (size_t i = 0; i < frame.size(); ++i) frame[i] = static_cast<uint8_t>(i * 37 + 11);
  bool ok = false;
  const uint32_t base = hash_of(frame, PixelFormat::rgb888, w, h, &ok);
  REQUIRE(ok);
  int unchanged = 0;
  for (size_t i = 0; i < frame.size(); ++i)
    for (uint8_t bit : {uint8_t{1}, uint8_t{0x80}}) {
      std::vector<uint8_t> f2 = frame;
      f2[i] ^= bit;
      bool ok2 = false;
      if (hash_of(f2, PixelFormat::rgb888, w, h, &ok2) == base) ++unchanged;
    }
  CHECK(unchanged == 0);
}

TEST_CASE("ChecksumSink: lines out of order or missing are reported") {
  ChecksumSink s;
  FrameInfo info;
  info.width = 4;
  info.height = 2;
  info.format = PixelFormat::rgb565_be;
  info.stride = 8;
  const uint8_t line[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  s.begin_frame(info);
  s.write_lines(1, 1, line);
  s.write_lines(0, 1, line);
  s.end_frame(true);
  CHECK_FALSE(s.in_order());
  CHECK_FALSE(s.complete());
  s.begin_frame(info);
  s.write_lines(0, 1, line);
  s.end_frame(true);
  CHECK_FALSE(s.complete());
}
