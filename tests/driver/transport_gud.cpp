// GUD host side against the request-level GUD device simulator: bring-up,
// format choice, full and partial frames (in strips when max_buffer_size is
// small), status polling, and faults injected at the USB seam: absent,
// permission denied, bogus descriptors, disconnect in mid-frame, timeout.
#include <cstring>
#include <string>

#include "devsim/gud_sim.hpp"
#include "driver_support.hpp"
#include "fixel_catch.hpp"
#include "gud/gud_display.hpp"
#include "gud/gud_protocol.hpp"
#include "usb_sim_ports.hpp"

using namespace fixel;
using namespace fixel::display;
using namespace fixel::devsim;
using namespace fixel::boards;
using fixel::testing::gradient_frame;
using fixel::testing::push_frame;
using fixel::testing::TestFrame;

namespace {
using Rig = fixel::testing::GudRig;
size_t frame_mismatches(const GudSim& sim, const TestFrame& t) {
  const unsigned bpp = bits_per_pixel(t.format) / 8;
  size_t bad = 0;
  for (uint32_t y = 0; y < t.h; ++y) bad += std::memcmp(sim.frame().data() + y * t.w * bpp, t.line(y), t.w * bpp) != 0;
  return bad;
}
}  // namespace

TEST_CASE("GUD: bring-up and a full frame in RGB565 and XRGB8888", "[gud]") {
  for (bool xrgb : {false, true}) {
    INFO((xrgb ? "XRGB8888" : "RGB565"));
    GudConfig g;
    g.prefer_xrgb8888 = xrgb;
    Rig rig({}, g);
    REQUIRE(rig.display.init() == BusStatus::ok);
    INFO(rig.display.last_error());
    CHECK(rig.sim.enabled());
    CHECK(rig.display.width() == 320);
    CHECK(rig.display.height() == 240);
    CHECK(rig.display.format() == (xrgb ? PixelFormat::xrgb8888 : PixelFormat::rgb565_le));
    const auto t = gradient_frame(320, 240, rig.display.format(), 3);
    REQUIRE(push_frame(rig.display, t, 8));
    CHECK(rig.sim.errors().empty());
    CHECK(rig.sim.buffers_completed() == 1);
    CHECK(frame_mismatches(rig.sim, t) == 0);
    // Status was polled after every SET (4 at bring-up + 1 per buffer).
    CHECK(rig.display.counts().status_polls == 5);
  }
}

TEST_CASE("GUD: a device without RGB565 gets XRGB8888, without either a clear error", "[gud]") {
  GudSimConfig c;
  c.formats = {0x80};
  Rig a(c);
  REQUIRE(a.display.init() == BusStatus::ok);
  CHECK(a.display.gud_format() == gud::FORMAT_XRGB8888);
  c.formats = {0x01, 0x08};
  Rig b(c);
  CHECK(b.display.init() == BusStatus::protocol);
  CHECK(b.display.last_error().find("offers formats 0x01 0x08") != std::string::npos);
}

TEST_CASE("GUD: partial updates and strips that fit max_buffer_size", "[gud]") {
  GudSimConfig c;
  c.max_buffer_size = 10000;  // 15 lines of 320 RGB565 pixels
  c.busy_replies = 2;          // the device says busy twice after each SET
  Rig rig(c);
  REQUIRE(rig.display.init() == BusStatus::ok);
  const auto a = gradient_frame(320, 240, PixelFormat::rgb565_le, 1);
  REQUIRE(push_frame(rig.display, a, 4));
  CHECK(rig.sim.buffers_completed() == 16);  // ceil(240 / 15)
  CHECK(frame_mismatches(rig.sim, a) == 0);
  const auto b = gradient_frame(320, 240, PixelFormat::rgb565_le, 2);
  rig.display.set_dirty(Rect{17, 33, 100, 50});
  const auto before = rig.display.counts();
  REQUIRE(push_frame(rig.display, b, 4));
  CHECK(rig.display.counts().bulk_bytes - before.bulk_bytes == 100u * 50u * 2u);
  CHECK(rig.sim.errors().empty());
  size_t bad = 0;
  for (uint32_t y = 0; y < 240; ++y)
    for (uint32_t x = 0; x < 320; ++x) {
      const bool in = x >= 17 && x < 117 && y >= 33 && y < 83;
      bad += std::memcmp(rig.sim.frame().data() + (y * 320 + x) * 2, (in ? b : a).line(y) + x * 2, 2) != 0;
    }
  CHECK(bad == 0);
}

TEST_CASE("GUD faults: clear errors, reconnect, never a corrupted next frame", "[gud][fault]") {
  SECTION("device absent / permission denied") {
    Rig rig;
    rig.opener.refuse = kUsbNotFound;
    CHECK(rig.display.init() == BusStatus::absent);
    CHECK(rig.display.last_error().find("1d50:614d") != std::string::npos);
    rig.opener.refuse = kUsbAccess;
    CHECK(rig.display.init() == BusStatus::permission);
    CHECK_FALSE(push_frame(rig.display, gradient_frame(320, 240, PixelFormat::rgb565_le)));
  }
  SECTION("bogus descriptors") {
    struct Bad { std::vector<uint8_t> raw; const char* why; };
    gud::DisplayDescriptor good;
    good.max_width = good.min_width = 320;
    good.max_height = good.min_height = 240;
    auto with = [&](auto f) { gud::DisplayDescriptor d = good; f(d); return gud::encode(d); };
    const auto full = gud::encode(good);
    const Bad cases[] = {
        {with([](auto& d) { d.magic = 0x12345678; }), "bad magic"},
        {with([](auto& d) { d.version = 0; }), "version 0"},
        {with([](auto& d) { d.version = 7; }), "version 7 is not supported"},
        {with([](auto& d) { d.max_width = 0; }), "is 0"},
        {with([](auto& d) { d.min_height = 999; }), "min size exceeds max"},
        {std::vector<uint8_t>(full.begin(), full.begin() + 12), "12 bytes, expected 30"},
        {{}, ""},
    };
    for (const Bad& c : cases) {
      if (c.raw.empty()) break;
      INFO(c.why);
      GudSimConfig sc;
      sc.raw_descriptor = c.raw;
      Rig rig(sc);
      CHECK(rig.display.init() == BusStatus::protocol);
      CHECK(rig.display.last_error().find(c.why) != std::string::npos);
    }
  }
  SECTION("disconnect in mid-frame, then reconnect") {
    GudSimConfig c;
    c.max_buffer_size = 32000;  // several bulk transfers per frame
    Rig rig(c);
    REQUIRE(rig.display.init() == BusStatus::ok);
    rig.opener.last->arm(UsbFault::disconnect, 2);
    CHECK_FALSE(push_frame(rig.display, gradient_frame(320, 240, PixelFormat::rgb565_le, 1), 8));
    CHECK(rig.display.last_status() == BusStatus::disconnected);
    CHECK(rig.display.last_error().find("bulk transfer") != std::string::npos);
    // Still unplugged: the next frame is refused at once, not hung.
    CHECK_FALSE(push_frame(rig.display, gradient_frame(320, 240, PixelFormat::rgb565_le, 2), 8));
    // Replugged: init() reopens; the next frame is whole.
    REQUIRE(rig.display.init() == BusStatus::ok);
    const auto t = gradient_frame(320, 240, PixelFormat::rgb565_le, 3);
    REQUIRE(push_frame(rig.display, t, 8));
    CHECK(frame_mismatches(rig.sim, t) == 0);
    CHECK(rig.opener.opens == 2);
  }
  SECTION("timeout or short bulk write: that frame fails, the next is whole") {
    for (UsbFault f : {UsbFault::timeout, UsbFault::short_write, UsbFault::stall}) {
      Rig rig;
      REQUIRE(rig.display.init() == BusStatus::ok);
      rig.opener.last->arm(f, 0);
      CHECK_FALSE(push_frame(rig.display, gradient_frame(320, 240, PixelFormat::rgb565_le, 1), 8));
      CHECK(rig.display.last_status() != BusStatus::ok);
      rig.sim.clear_errors();
      const auto t = gradient_frame(320, 240, PixelFormat::rgb565_le, 4);
      REQUIRE(push_frame(rig.display, t, 8));
      CHECK(rig.display.last_status() == BusStatus::ok);
      CHECK(frame_mismatches(rig.sim, t) == 0);
    }
  }
  SECTION("a device that stays busy times out instead of hanging") {
    GudSimConfig c;
    c.busy_replies = 1000;
    Rig rig(c);
    CHECK(rig.display.init() == BusStatus::timeout);
    CHECK(rig.display.last_error().find("busy") != std::string::npos);
  }
}
