// GUD resource limits: a device whose descriptor and mode would make the host buffer more
// than GudConfig allows (up to 16384 x 16384 x 4 = 1 GiB) is refused at init(), with an
// error naming the field and the limit, before anything large is allocated and before the
// device is asked to commit the mode; begin_frame() after such a refusal allocates nothing.
// The allocation probe replaces this executable's operator new (alloc_probe.hpp).
#include <string>

#include "alloc_probe.hpp"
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
using fixel::testing::AllocProbe;

namespace {
using Rig = fixel::testing::GudRig;

// Much less than any frame the limits refuse, much more than bring-up needs.
constexpr size_t kSmall = 1u << 20;

GudSimConfig sim_of(uint16_t w, uint16_t h, std::vector<uint8_t> formats = {0x40, 0x80}) {
  GudSimConfig c;
  c.width = w;
  c.height = h;
  c.formats = std::move(formats);
  return c;
}

// A frame of the display's claimed size, begun without any pixel buffer of that size.
bool try_begin(GudDisplay& d) {
  FrameInfo info;
  info.width = d.width();
  info.height = d.height();
  info.format = d.format();
  info.stride = line_bytes(info.format, info.width);
  const bool ok = d.begin_frame(info);
  if (ok) d.end_frame(false);
  return ok;
}
}  // namespace

TEST_CASE("GUD: a 16384x16384 mode is refused at init before any large allocation", "[gud][limits]") {
  // A descriptor check_descriptor() accepts (sizes up to 16384) with a preferred mode of
  // that size: 1 GiB in XRGB8888, 512 MiB in RGB565.
  for (bool xrgb : {false, true}) {
    INFO((xrgb ? "XRGB8888" : "RGB565"));
    GudConfig g;
    g.prefer_xrgb8888 = xrgb;
    Rig rig(sim_of(16384, 16384), g);
    AllocProbe::reset();
    CHECK(rig.display.init() == BusStatus::protocol);
    const std::string err = rig.display.last_error();
    INFO(err);
    CHECK(err.find("hdisplay 16384") != std::string::npos);
    CHECK(err.find("GudConfig::max_width") != std::string::npos);
    CHECK(err.find("8192") != std::string::npos);
    // The device was never told to commit the mode (it would size its own frame from it).
    CHECK_FALSE(rig.sim.enabled());
    CHECK(rig.sim.frame().empty());
    // A frame attempted anyway is refused and allocates nothing either.
    CHECK_FALSE(try_begin(rig.display));
    CHECK(rig.display.last_status() != BusStatus::ok);
    CHECK(AllocProbe::largest() < kSmall);
  }
}

TEST_CASE("GUD: a mode within the side limits but above max_frame_bytes is refused", "[gud][limits]") {
  // 8000 x 8000 XRGB8888 = 256,000,000 bytes > 64 MiB; 8000 x 8000 RGB565 = 128,000,000 too.
  struct Case { std::vector<uint8_t> formats; const char* bytes; const char* fmt; };
  const Case cases[] = {{{0x80}, "256000000 bytes", "XRGB8888"}, {{0x40}, "128000000 bytes", "RGB565"}};
  for (const Case& c : cases) {
    INFO(c.fmt);
    Rig rig(sim_of(8000, 8000, c.formats));
    AllocProbe::reset();
    CHECK(rig.display.init() == BusStatus::protocol);
    const std::string err = rig.display.last_error();
    INFO(err);
    CHECK(err.find(c.bytes) != std::string::npos);
    CHECK(err.find(c.fmt) != std::string::npos);
    CHECK(err.find("GudConfig::max_frame_bytes") != std::string::npos);
    CHECK(err.find(std::to_string(64u << 20)) != std::string::npos);
    CHECK_FALSE(rig.sim.enabled());
    CHECK_FALSE(try_begin(rig.display));
    CHECK(AllocProbe::largest() < kSmall);
  }
}

TEST_CASE("GUD: configured limits are inclusive and name the field they stop", "[gud][limits]") {
  const uint64_t frame = 320u * 240u * 2u;  // the simulator's default mode in RGB565
  SECTION("max_frame_bytes exactly one frame: accepted, and the frame goes through") {
    GudConfig g;
    g.max_frame_bytes = frame;
    Rig rig({}, g);
    REQUIRE(rig.display.init() == BusStatus::ok);
    const auto t = fixel::testing::gradient_frame(320, 240, PixelFormat::rgb565_le, 5);
    AllocProbe::reset();
    REQUIRE(fixel::testing::push_frame(rig.display, t, 8));
    CHECK(rig.sim.errors().empty());
    // The largest allocation is the one-frame strip buffer (the simulator's bulk copy is
    // the same size): exactly the configured limit, not more.
    CHECK(AllocProbe::largest() == frame);
  }
  SECTION("one byte less: refused") {
    GudConfig g;
    g.max_frame_bytes = frame - 1;
    Rig rig({}, g);
    CHECK(rig.display.init() == BusStatus::protocol);
    CHECK(rig.display.last_error().find("153600 bytes per frame") != std::string::npos);
    CHECK(rig.display.last_error().find("max_frame_bytes") != std::string::npos);
  }
  SECTION("max_width and max_height") {
    GudConfig gw;
    gw.max_width = 319;
    Rig a({}, gw);
    CHECK(a.display.init() == BusStatus::protocol);
    CHECK(a.display.last_error().find("hdisplay 320 exceeds the host limit of 319 (GudConfig::max_width)") !=
          std::string::npos);
    GudConfig gh;
    gh.max_height = 239;
    Rig b({}, gh);
    CHECK(b.display.init() == BusStatus::protocol);
    CHECK(b.display.last_error().find("vdisplay 240 exceeds the host limit of 239 (GudConfig::max_height)") !=
          std::string::npos);
    GudConfig ok;
    ok.max_width = 320;
    ok.max_height = 240;
    Rig c({}, ok);
    CHECK(c.display.init() == BusStatus::ok);
  }
}

TEST_CASE("GUD: after a refused device, a good one on reconnect works", "[gud][limits]") {
  // The same display object: the refused mode must not linger into the next bring-up.
  GudSim big(sim_of(16384, 16384));
  GudSim good(sim_of(320, 240));
  fixel::testing::GudSimPort big_port(big), good_port(good);
  struct Switch final : UsbOpener {
    UsbOpener* to = nullptr;
    std::unique_ptr<UsbPort> open(const UsbMatch& m, int* err) override { return to->open(m, err); }
  } sw;
  fixel::testing::SimOpener big_open(big_port), good_open(good_port);
  sw.to = &big_open;
  GudDisplay d(sw, GudConfig{});
  CHECK(d.init() == BusStatus::protocol);
  CHECK_FALSE(try_begin(d));
  sw.to = &good_open;
  REQUIRE(d.init() == BusStatus::ok);
  const auto t = fixel::testing::gradient_frame(320, 240, PixelFormat::rgb565_le, 6);
  REQUIRE(fixel::testing::push_frame(d, t, 8));
  CHECK(good.buffers_completed() == 1);
  CHECK(good.errors().empty());
}
