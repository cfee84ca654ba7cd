// Fuzz target gud_descriptor: the GUD wire decoders and descriptor checks
// (boards/gud/gud_protocol.hpp), then the whole host-side bring-up and one frame
// (boards/gud/gud_display.hpp) against a hostile device: every control IN reply (descriptor,
// formats, connectors, modes, status), its length, and every transfer's outcome come from
// the input.
// Oracles: decode(encode(x)) round-trips and decode() never reads past n; an accepted
// descriptor passes check_descriptor(); an initialised display has a size within the
// descriptor's maxima and GudConfig's limits (taken from the input) and a format fixel
// renders; a frame after a failed init() is refused; during a frame every SET_BUFFER rectangle
// lies inside the mode, fits max_buffer_size, and is followed by a bulk OUT of exactly its
// announced length.
#include <cstring>
#include <memory>
#include <vector>

#include "fuzz_input.hpp"
#include "fuzz_target.hpp"
#include "gud/gud_display.hpp"
#include "gud/gud_protocol.hpp"

namespace {

using namespace fixel;
using fixel::fuzz::FuzzInput;

struct Device {
  explicit Device(FuzzInput i) : in(i) {}
  FuzzInput in;
  gud::DisplayDescriptor desc;  // as last reported, if it decoded
  bool have_desc = false;
  uint16_t mode_w = 0, mode_h = 0;
  uint32_t pending_bulk = 0;  // announced by the last SET_BUFFER, not yet sent
  bool expect_bulk = false;
  uint64_t announced = 0, sent = 0;
};

class HostilePort final : public boards::UsbPort {
 public:
  explicit HostilePort(Device& d) : d_(d) {}
  int control(uint8_t type, uint8_t req, uint16_t, uint16_t, uint8_t* data, uint16_t length, unsigned) override {
    const uint8_t k = d_.in.u8();
    if (k >= 0xF8) return -static_cast<int>(k - 0xF7);  // kUsbIo .. kUsbOverflow
    if (type & boards::kUsbDirIn) {
      const uint16_t n = static_cast<uint16_t>(k % (length + 1u));
      for (uint16_t i = 0; i < n; ++i) data[i] = d_.in.u8();
      if (req == gud::REQ_GET_DESCRIPTOR) d_.have_desc = gud::decode(data, n, d_.desc);
      return n;
    }
    if (req == gud::REQ_SET_BUFFER) {
      FUZZ_CHECK(!d_.expect_bulk, "SET_BUFFER before the previous buffer's bulk transfer");
      gud::SetBuffer b;
      FUZZ_CHECK(gud::decode(data, length, b), "SET_BUFFER request of the wrong size");
      FUZZ_CHECK(b.width >= 1 && b.height >= 1 && b.x + b.width <= d_.mode_w && b.y + b.height <= d_.mode_h,
                 "SET_BUFFER rectangle outside the mode");
      FUZZ_CHECK(d_.desc.max_buffer_size == 0 || b.length <= d_.desc.max_buffer_size,
                 "SET_BUFFER larger than max_buffer_size");
      d_.pending_bulk = b.length;
      d_.expect_bulk = true;
      d_.announced += b.length;
    }
    return length;
  }
  int bulk_out(uint8_t, const uint8_t*, int length, int* transferred, unsigned) override {
    FUZZ_CHECK(d_.expect_bulk && static_cast<uint32_t>(length) == d_.pending_bulk,
               "bulk OUT length differs from the SET_BUFFER announcement");
    d_.expect_bulk = false;
    const uint8_t k = d_.in.u8();
    if (k >= 0xF8) {
      *transferred = length / 2;
      return -static_cast<int>(k - 0xF7);
    }
    *transferred = k == 0xF7 ? length / 2 : length;  // 0xF7: a short write
    d_.sent += static_cast<uint64_t>(*transferred);
    return boards::kUsbOk;
  }
  int bulk_in(uint8_t, uint8_t*, int, int* transferred, unsigned) override {
    *transferred = 0;
    return boards::kUsbPipe;
  }

 private:
  Device& d_;
};

class HostileOpener final : public boards::UsbOpener {
 public:
  explicit HostileOpener(Device& d) : d_(d) {}
  std::unique_ptr<boards::UsbPort> open(const boards::UsbMatch&, int* error) override {
    if (d_.in.u8() == 0xFF) {
      *error = boards::kUsbNotFound;
      return nullptr;
    }
    *error = boards::kUsbOk;
    return std::make_unique<HostilePort>(d_);
  }

 private:
  Device& d_;
};

void roundtrip(const uint8_t* data, size_t size) {
  gud::DisplayDescriptor d;
  if (gud::decode(data, size, d)) {
    FUZZ_CHECK(size >= gud::DisplayDescriptor::kSize, "decoded a descriptor from too few bytes");
    const auto e = gud::encode(d);
    FUZZ_CHECK(e.size() == gud::DisplayDescriptor::kSize && std::memcmp(e.data(), data, e.size()) == 0,
               "descriptor does not round-trip");
    (void)gud::check_descriptor(d);
  }
  gud::DisplayMode m;
  if (gud::decode(data, size, m)) {
    const auto e = gud::encode(m);
    FUZZ_CHECK(e.size() == gud::DisplayMode::kSize && std::memcmp(e.data(), data, e.size()) == 0,
               "mode does not round-trip");
  }
  gud::SetBuffer b;
  if (gud::decode(data, size, b)) {
    const auto e = gud::encode(b);
    FUZZ_CHECK(e.size() == gud::SetBuffer::kSize && std::memcmp(e.data(), data, e.size()) == 0,
               "set_buffer does not round-trip");
  }
}

}  // namespace

FIXEL_FUZZ_TARGET(gud_descriptor) {
  roundtrip(data, size);

  Device dev(FuzzInput(data, size));
  HostileOpener opener(dev);
  boards::GudConfig cfg;
  cfg.prefer_xrgb8888 = dev.in.flag();
  cfg.busy_polls = dev.in.u8() % 4;
  // Host limits from the input, at most 1 MiB per frame, so that every accepted mode can
  // be sent whole and the limit checks themselves are exercised (at 0, every mode fails).
  cfg.max_frame_bytes = dev.in.u32() % ((1u << 20) + 1);
  cfg.max_width = dev.in.u16();
  cfg.max_height = dev.in.u16();
  boards::GudDisplay gud_display(opener, cfg);
  for (int attempt = 0; attempt < 2; ++attempt) {  // the second one is a reconnect
    dev.have_desc = false;
    if (gud_display.init() != display::BusStatus::ok) {
      // Whatever mode was half-read, no frame may start (nor size a buffer) from it.
      FrameInfo info;
      info.width = gud_display.width();
      info.height = gud_display.height();
      info.format = gud_display.format();
      info.stride = line_bytes(info.format, info.width);
      FUZZ_CHECK(!gud_display.begin_frame(info), "a frame began after a failed init()");
      continue;
    }
    FUZZ_CHECK(dev.have_desc && gud::check_descriptor(gud_display.descriptor()).empty(),
               "initialised with a descriptor check_descriptor() refuses");
    const uint16_t w = gud_display.width(), h = gud_display.height();
    FUZZ_CHECK(w >= 1 && h >= 1 && w <= gud_display.descriptor().max_width && h <= gud_display.descriptor().max_height,
               "mode outside the descriptor's size limits");
    FUZZ_CHECK(gud_display.format() == PixelFormat::rgb565_le || gud_display.format() == PixelFormat::xrgb8888,
               "a format fixel does not render");
    FUZZ_CHECK(w <= cfg.max_width && h <= cfg.max_height &&
                   uint64_t{w} * h * gud::format_bytes(gud_display.gud_format()) <= cfg.max_frame_bytes,
               "initialised with a mode beyond GudConfig's limits");
    dev.mode_w = w;
    dev.mode_h = h;
    const uint8_t dirty = dev.in.u8();
    if (dirty & 1) gud_display.set_dirty({dev.in.u16(), dev.in.u16(), dev.in.u16(), dev.in.u16()});
    FrameInfo info;
    info.width = w;
    info.height = h;
    info.format = gud_display.format();
    info.stride = line_bytes(info.format, w);
    std::vector<uint8_t> line(info.stride, 0x5A);
    dev.announced = dev.sent = 0;
    if (gud_display.begin_frame(info)) {
      bool ok = true;
      for (uint16_t y = 0; y < h && ok; ++y) ok = gud_display.write_lines(y, 1, line.data());
      gud_display.end_frame(ok);
      FUZZ_CHECK(dev.sent <= dev.announced, "more bulk bytes than SET_BUFFER announced");
    }
    dev.expect_bulk = false;
  }
}
