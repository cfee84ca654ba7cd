// FT232H MPSSE bridge: the transport's byte stream decoded by the MPSSE
// simulator into SPI bytes + D/C + reset, which drive the DCS panel simulator.
// The whole USB-bridge path is tested except libusb itself; faults are
// injected at the USB seam.
#include <string>

#include "devsim/dcs_panel_sim.hpp"
#include "devsim/ft232h_sim.hpp"
#include "driver_support.hpp"
#include "fixel/display/dcs_panel.hpp"
#include "fixel_catch.hpp"
#include "ft232h/ft232h_bus.hpp"
#include "ft232h/mpsse.hpp"
#include "usb/fault_port.hpp"
#include "usb_sim_ports.hpp"

using namespace fixel;
using namespace fixel::display;
using namespace fixel::devsim;
using namespace fixel::boards;
using fixel::testing::gradient_frame;
using fixel::testing::push_frame;
using fixel::testing::rotate_to_glass;

namespace {
struct Rig {
  VirtualClock clock;
  DcsPanelSim panel;
  Ft232hSim bridge;
  fixel::testing::Ft232hSimPort port;
  fixel::testing::SimOpener opener;
  Ft232hBus bus;
  explicit Rig(DcsGlass g, Ft232hConfig cfg = {})
      : panel(std::move(g)),
        bridge(panel, cfg.dc_pin, cfg.reset_pin, [this] { return clock.now_us(); }),
        port(bridge),
        opener(port),
        bus(opener, clock, cfg) {}
};

size_t mismatches(const DcsPanelSim& sim, const fixel::testing::TestFrame& t, uint8_t rot) {
  const auto vis = sim.visible();
  const auto& g = sim.glass();
  size_t bad = 0;
  for (uint32_t y = 0; y < t.h; ++y)
    for (uint32_t x = 0; x < t.w; ++x) {
      const auto p = rotate_to_glass(x, y, rot, g.w, g.h);
      bad += vis[p.v * g.w + p.u] != rgb565_to_666(static_cast<uint16_t>((t.line(y)[2 * x] << 8) | t.line(y)[2 * x + 1]));
    }
  return bad;
}
}  // namespace

TEST_CASE("MPSSE clock divisor follows AN_108", "[ft232h]") {
  CHECK(mpsse::divisor_for(30000000) == 0);
  CHECK(mpsse::sck_hz(0) == 30000000);
  CHECK(mpsse::divisor_for(10000000) == 2);
  CHECK(mpsse::sck_hz(2) == 10000000);
  CHECK(mpsse::divisor_for(1000000) == 29);
  CHECK(mpsse::sck_hz(mpsse::divisor_for(7000000)) <= 7000000);  // never faster than asked
  CHECK(mpsse::sck_hz(mpsse::divisor_for(7000000)) == 6000000);
  CHECK(mpsse::divisor_for(100) == 0xFFFF);
}

TEST_CASE("ft232h-ili9341: the panel behind the bridge shows the frame", "[ft232h]") {
  for (uint8_t rot : {uint8_t(1), uint8_t(0)}) {
    Rig rig(glass_ili9341_240x320());
    REQUIRE(rig.bus.open() == BusStatus::ok);
    DcsPanel panel(rig.bus, kIli9341_240x320, rot);
    REQUIRE(panel.init() == BusStatus::ok);
    const auto t = gradient_frame(panel.width(), panel.height(), PixelFormat::rgb565_be, rot);
    REQUIRE(push_frame(panel, t, 16));
    INFO((rig.bridge.errors().empty() ? std::string() : rig.bridge.errors()[0]));
    CHECK(rig.bridge.errors().empty());
    INFO((rig.panel.errors().empty() ? std::string() : rig.panel.errors()[0]));
    CHECK(rig.panel.errors().empty());
    CHECK(rig.panel.display_problem() == "");
    CHECK(rig.bridge.sck_hz() == 30000000);
    CHECK(mismatches(rig.panel, t, rot) == 0);
  }
}

TEST_CASE("FT232H: a full 240x240 RGB565 frame carries < 1 % overhead on USB", "[ft232h][wire]") {
  Rig rig(glass_st7789_240x240());
  REQUIRE(rig.bus.open() == BusStatus::ok);
  DcsPanel panel(rig.bus, kSt7789_240x240, 0);
  REQUIRE(panel.init() == BusStatus::ok);
  const auto t = gradient_frame(240, 240, PixelFormat::rgb565_be);
  const auto before = rig.bus.counts();
  REQUIRE(push_frame(panel, t, 1));
  const uint64_t usb = rig.bus.counts().usb_bytes - before.usb_bytes;
  const uint64_t spi = rig.bus.counts().spi_bytes - before.spi_bytes;
  const uint64_t minimum = 240u * 240u * 2u + 11u;  // pixels + CASET(1+4) RASET(1+4) RAMWR(1)
  CHECK(spi == minimum);
  const double overhead = double(usb - minimum) / double(minimum);
  WARN("FT232H full frame: " << usb << " USB bytes for " << minimum << " minimum, overhead " << overhead * 100 << " %");
  CHECK(overhead < 0.01);
  CHECK(mismatches(rig.panel, t, 0) == 0);
  // Partial update: only the rectangle's pixels plus the window commands.
  panel.set_dirty(Rect{10, 10, 40, 30});
  const auto b2 = rig.bus.counts();
  REQUIRE(push_frame(panel, gradient_frame(240, 240, PixelFormat::rgb565_be, 3), 1));
  const uint64_t pusb = rig.bus.counts().usb_bytes - b2.usb_bytes;
  const uint64_t pmin = 40u * 30u * 2u + 11u;
  WARN("FT232H partial 40x30: " << pusb << " USB bytes for " << pmin << " minimum");
  CHECK(rig.bus.counts().spi_bytes - b2.spi_bytes == pmin);
  CHECK(pusb < pmin + 64);
}

TEST_CASE("FT232H faults give a clear status and never corrupt the next frame", "[ft232h][fault]") {
  SECTION("device absent") {
    Rig rig(glass_ili9341_240x320());
    rig.opener.refuse = kUsbNotFound;
    CHECK(rig.bus.open() == BusStatus::absent);
    CHECK(rig.bus.last_error().find("0403:6014") != std::string::npos);
    CHECK(rig.bus.last_error().find("not found") != std::string::npos);
  }
  SECTION("permission denied") {
    Rig rig(glass_ili9341_240x320());
    rig.opener.refuse = kUsbAccess;
    CHECK(rig.bus.open() == BusStatus::permission);
    CHECK(rig.bus.last_error().find("udev") != std::string::npos);
  }
  for (UsbFault f : {UsbFault::disconnect, UsbFault::timeout, UsbFault::short_write, UsbFault::stall}) {
    DYNAMIC_SECTION("fault " << int(f) << " in mid-frame") {
      Ft232hConfig cfg;
      cfg.batch_bytes = 8192;  // many bulk writes per frame
      Rig rig(glass_ili9341_240x320(), cfg);
      rig.opener.on_open = [&rig] { rig.bridge.power_cycle(); };
      REQUIRE(rig.bus.open() == BusStatus::ok);
      DcsPanel panel(rig.bus, kIli9341_240x320, 0);
      REQUIRE(panel.init() == BusStatus::ok);
      rig.opener.last->arm(f, 5);
      const auto a = gradient_frame(240, 320, PixelFormat::rgb565_be, 1);
      const bool ok = push_frame(panel, a, 8);
      if (f == UsbFault::short_write) {
        CHECK(ok);  // the rest of a short write is resent
        CHECK(panel.last_status() == BusStatus::ok);
      } else {
        CHECK_FALSE(ok);
        CHECK(panel.last_status() == (f == UsbFault::disconnect ? BusStatus::disconnected
                                      : f == UsbFault::timeout  ? BusStatus::timeout
                                                                : BusStatus::protocol));
        CHECK_FALSE(rig.bus.last_error().empty());
      }
      if (f == UsbFault::disconnect) rig.opener.last->heal();  // cable back in
      // The next frame: the bus re-syncs (or reconnects) and the image is whole.
      const auto b = gradient_frame(240, 320, PixelFormat::rgb565_be, 2);
      bool ok2 = push_frame(panel, b, 8);
      if (rig.bus.take_reconnected()) {
        CHECK(f == UsbFault::disconnect);
        REQUIRE(panel.init() == BusStatus::ok);
        ok2 = push_frame(panel, b, 8);
      }
      REQUIRE(ok2);
      CHECK(panel.last_status() == BusStatus::ok);
      CHECK(mismatches(rig.panel, b, 0) == 0);
    }
  }
  SECTION("an interface without both bulk endpoints is refused, naming what it has") {
    struct WrongEndpoints final : UsbPort {
      int control(uint8_t, uint8_t, uint16_t, uint16_t, uint8_t*, uint16_t, unsigned) override { return 0; }
      int bulk_out(uint8_t, const uint8_t*, int, int*, unsigned) override { return kUsbIo; }
      int bulk_in(uint8_t, uint8_t*, int, int*, unsigned) override { return kUsbIo; }
      UsbEndpoints endpoints() const override { return {true, 0, 0x81, "0x81 bulk IN, 0x02 interrupt OUT"}; }
    } wrong;
    struct Opener final : UsbOpener {
      explicit Opener(UsbPort& p) : p_(p) {}
      std::unique_ptr<UsbPort> open(const UsbMatch&, int* err) override { *err = kUsbOk; return std::make_unique<FaultPort>(p_); }
      UsbPort& p_;
    } op(wrong);
    VirtualClock clock;
    Ft232hBus bus(op, clock, Ft232hConfig{});
    CHECK(bus.open() == BusStatus::protocol);
    CHECK(bus.last_error() == "FT232H: the interface has no bulk OUT endpoint (its endpoints: 0x81 bulk IN, 0x02 interrupt OUT)");
    CHECK(usb_missing_bulk({true, 0x02, 0, ""}, true, true) == "the interface has no bulk IN endpoint (its endpoints: none)");
    CHECK(usb_missing_bulk({true, 0, 0, ""}, true, true).find("no bulk IN or OUT endpoint") != std::string::npos);
    CHECK(usb_missing_bulk({}, true, true).empty());  // a simulator: not known, the defaults apply
  }
  SECTION("a device that is not an MPSSE bridge fails the sync") {
    struct Mute final : UsbPort {
      int control(uint8_t, uint8_t, uint16_t, uint16_t, uint8_t*, uint16_t, unsigned) override { return 0; }
      int bulk_out(uint8_t, const uint8_t*, int len, int* t, unsigned) override { *t = len; return kUsbOk; }
      int bulk_in(uint8_t, uint8_t* d, int, int* t, unsigned) override { d[0] = 0x32; d[1] = 0x60; *t = 2; return kUsbOk; }
    } mute;
    fixel::testing::SimOpener op(mute);
    VirtualClock clock;
    Ft232hBus bus(op, clock, Ft232hConfig{});
    CHECK(bus.open() == BusStatus::protocol);
    CHECK(bus.last_error().find("sync") != std::string::npos);
  }
}
