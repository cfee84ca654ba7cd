// Seeds for the gud_descriptor target (targets/gud_descriptor.cpp): scripted devices, in
// exactly the order that target reads its input: the host's GudConfig (prefer-XRGB flag,
// busy-poll count, max_frame_bytes, max_width, max_height), then for each USB event one
// byte (a control IN reply length, or an outcome: >= 0xF8 an error, 0xF7 a short bulk
// write) followed by the reply bytes. Change both together; test_fuzz_replay checks that
// corpus/gud_descriptor/ holds what this file writes.
#include <iterator>

#include "gud/gud_protocol.hpp"
#include "seed_writer.hpp"
#include "seeds.hpp"

namespace fixel::fuzz {
namespace {

gud::DisplayDescriptor desc(uint32_t flags = 0, uint32_t max_buf = 0, uint32_t magic = gud::kMagic) {
  gud::DisplayDescriptor d;
  d.magic = magic;
  d.flags = flags;
  d.max_buffer_size = max_buf;
  d.min_width = 1, d.max_width = 320, d.min_height = 1, d.max_height = 240;
  return d;
}

gud::DisplayMode mode(uint16_t w, uint16_t h, uint32_t flags = 0) {
  gud::DisplayMode m;
  m.clock = 6000;
  m.hdisplay = w, m.hsync_start = static_cast<uint16_t>(w + 1), m.hsync_end = static_cast<uint16_t>(w + 2),
  m.htotal = static_cast<uint16_t>(w + 3);
  m.vdisplay = h, m.vsync_start = static_cast<uint16_t>(h + 1), m.vsync_end = static_cast<uint16_t>(h + 2),
  m.vtotal = static_cast<uint16_t>(h + 3);
  m.flags = flags;
  return m;
}

// The formats the scripted device offers by default. A named array, copied by range: GCC 12
// at -O3 reads the hidden array behind a brace-initialised vector member as "maybe
// uninitialized" inside Script's implicit constructor.
constexpr uint8_t kDefaultFormats[] = {gud::FORMAT_RGB565, gud::FORMAT_XRGB8888};

struct Script {
  bool prefer_xrgb = false;
  unsigned polls = 2;
  uint32_t max_frame_bytes = 1u << 20;
  uint16_t max_width = 8192, max_height = 8192;
  gud::DisplayDescriptor descriptor = desc();
  std::vector<uint8_t> formats{std::begin(kDefaultFormats), std::end(kDefaultFormats)};
  std::vector<gud::DisplayMode> modes = {mode(32, 24, gud::MODE_FLAG_PREFERRED)};
  bool status_on_set = false;
  unsigned frames = 1;  // SET_BUFFERs per frame
  uint8_t bulk = 0x00;  // outcome of each bulk transfer
  bool dirty = false;
  uint16_t dx = 0, dy = 0, dw = 0, dh = 0;
};

void reply(SeedWriter& o, const std::vector<uint8_t>& b) {
  o.u8(static_cast<unsigned>(b.size()));
  o.bytes(b);
}

std::vector<uint8_t> write(const Script& s) {
  SeedWriter o;
  o.flag(s.prefer_xrgb);
  o.u8(s.polls);
  o.u32(s.max_frame_bytes);
  o.u16(s.max_width);
  o.u16(s.max_height);
  for (int attempt = 0; attempt < 2; ++attempt) {  // init, then the reconnect
    o.u8(0);                                        // open succeeds
    reply(o, gud::encode(s.descriptor));
    reply(o, s.formats);
    reply(o, gud::encode(gud::Connector{1, 0}));
    std::vector<uint8_t> modes;
    for (const auto& m : s.modes) {
      const auto e = gud::encode(m);
      modes.insert(modes.end(), e.begin(), e.end());
    }
    reply(o, modes);
    for (int i = 0; i < 4; ++i) {  // SET_STATE_CHECK, COMMIT, CONTROLLER_ENABLE, DISPLAY_ENABLE
      o.u8(0);
      if (s.status_on_set) reply(o, {gud::STATUS_OK});
    }
    o.u8(s.dirty ? 1 : 0);
    if (s.dirty) {
      o.u16(s.dx), o.u16(s.dy), o.u16(s.dw), o.u16(s.dh);
    }
    for (unsigned f = 0; f < s.frames; ++f) {
      o.u8(0);  // SET_BUFFER accepted
      if (s.status_on_set) reply(o, {gud::STATUS_OK});
      o.u8(s.bulk);
    }
  }
  return o.data();
}

template <typename F>
Script with(F f) {
  Script s;
  f(s);
  return s;
}

}  // namespace

Seeds gud_descriptor_seeds() {
  return {
      {"rgb565-32x24.bin", write(Script{})},
      {"xrgb8888-status-on-set.bin", write(with([](Script& s) {
         s.prefer_xrgb = true, s.status_on_set = true, s.descriptor = desc(gud::FLAG_STATUS_ON_SET);
       }))},
      {"strips-max-buffer.bin", write(with([](Script& s) { s.descriptor = desc(0, 32 * 2 * 5), s.frames = 5; }))},
      {"dirty-rect.bin", write(with([](Script& s) { s.dirty = true, s.dx = 4, s.dy = 3, s.dw = 10, s.dh = 8; }))},
      {"two-modes-no-preferred.bin", write(with([](Script& s) { s.modes = {mode(16, 16), mode(64, 48)}; }))},
      {"short-bulk.bin", write(with([](Script& s) { s.bulk = 0xF7; }))},
      {"bad-magic.bin", write(with([](Script& s) { s.descriptor = desc(0, 0, 0x12345678); }))},
      // One byte below the 32 x 24 RGB565 frame: init refuses the mode (max_frame_bytes).
      {"mode-over-frame-limit.bin", write(with([](Script& s) { s.max_frame_bytes = 32 * 24 * 2 - 1; }))},
      {"mode-over-width-limit.bin", write(with([](Script& s) { s.max_width = 31; }))},
      {"descriptor-only.bin", gud::encode(desc(0, 4096))},
  };
}

}  // namespace fixel::fuzz
