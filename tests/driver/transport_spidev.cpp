// Linux spidev + GPIO transport against the panel simulator: the transfers a
// SpidevBus issues (through its SpiPort / GpioPort seams) are what
// SPI_IOC_MESSAGE would put on the wire; the fake port feeds them, with the
// D/C level of the GPIO line at that moment, into the DCS panel simulator.
#include <cerrno>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>

#include "devsim/dcs_panel_sim.hpp"
#include "driver_support.hpp"
#include "fixel/display/dcs_panel.hpp"
#include "fixel_catch.hpp"
#include "common/clock.hpp"
#include "spidev-gpiod/spidev_bus.hpp"

using namespace fixel;
using namespace fixel::display;
using namespace fixel::devsim;
using namespace fixel::boards;
using fixel::testing::gradient_frame;
using fixel::testing::push_frame;
using fixel::testing::rotate_to_glass;

namespace {
constexpr int kDc = 25, kRst = 27, kBl = 24;

struct Wire final : SpiPort, GpioPort {
  Wire(DcsPanelSim& p, VirtualClock& c) : panel(p), clock(c) {}
  int configure(uint8_t m, uint32_t hz) override { mode = m; max_hz = hz; return 0; }
  int transfer(const uint8_t* tx, size_t len, uint32_t speed_hz) override {
    if (fail_in == 0) { fail_in = -1; return -fail_errno; }
    if (fail_in > 0) --fail_in;
    ++messages;
    if (len > max_len) max_len = len;
    speeds[speed_hz] += len;
    const size_t n = short_next ? len / 2 : len;
    short_next = false;
    panel.spi_bytes(lines[kDc], tx, n, clock.now_us());
    return static_cast<int>(n);
  }
  int set(int line, bool v) override {
    if (line == kRst && lines[kRst] != v) panel.reset_line(!v, clock.now_us());
    lines[line] = v;
    return 0;
  }
  DcsPanelSim& panel;
  VirtualClock& clock;
  std::map<int, bool> lines{{kDc, false}, {kRst, true}, {kBl, false}};
  std::map<uint32_t, uint64_t> speeds;  // bytes per speed
  uint8_t mode = 0xFF;
  uint32_t max_hz = 0;
  size_t max_len = 0;
  uint64_t messages = 0;
  int fail_in = -1, fail_errno = EIO;
  bool short_next = false;
};

SpidevConfig cfg4096() {
  SpidevConfig c;
  c.hz = 62500000;
  c.bufsiz = 4096;
  return c;
}
}  // namespace

TEST_CASE("spidev: rpi-st7789-240x240 shows the frame, transfers split at bufsiz", "[spidev]") {
  for (size_t bufsiz : {size_t(4096), size_t(1000), size_t(65536)}) {
    INFO("bufsiz " << bufsiz);
    VirtualClock clock;
    DcsPanelSim sim(glass_st7789_240x240());
    Wire wire(sim, clock);
    SpidevConfig cfg = cfg4096();
    cfg.bufsiz = bufsiz;
    SpidevBus bus(wire, wire, clock, cfg);
    REQUIRE(bus.configure() == BusStatus::ok);
    CHECK(wire.mode == 0);
    CHECK(wire.max_hz == 62500000);
    DcsPanel panel(bus, kSt7789_240x240, 2);
    REQUIRE(panel.init() == BusStatus::ok);
    CHECK(wire.lines[kBl]);  // backlight on after init
    const auto t = gradient_frame(240, 240, PixelFormat::rgb565_be, 7);
    wire.speeds.clear();
    REQUIRE(push_frame(panel, t, 1));
    CHECK(sim.errors().empty());
    CHECK(sim.display_problem() == "");
    CHECK(wire.max_len <= bufsiz);
    // Pixels at full speed, the 11 window bytes at the command speed.
    CHECK(wire.speeds[62500000] == 240u * 240u * 2u);
    CHECK(wire.speeds[10000000] == 11u);
    const auto vis = sim.visible();
    size_t bad = 0;
    for (uint32_t y = 0; y < 240; ++y)
      for (uint32_t x = 0; x < 240; ++x) {
        const auto p = rotate_to_glass(x, y, 2, 240, 240);
        bad += vis[p.v * 240 + p.u] != rgb565_to_666(static_cast<uint16_t>((t.line(y)[2 * x] << 8) | t.line(y)[2 * x + 1]));
      }
    CHECK(bad == 0);
  }
}

TEST_CASE("spidev: bytes on the wire per frame against the minimum", "[spidev][wire]") {
  VirtualClock clock;
  DcsPanelSim sim(glass_st7789_240x240());
  Wire wire(sim, clock);
  SpidevBus bus(wire, wire, clock, cfg4096());
  REQUIRE(bus.configure() == BusStatus::ok);
  DcsPanel panel(bus, kSt7789_240x240, 0);
  REQUIRE(panel.init() == BusStatus::ok);
  const auto before = bus.counts();
  REQUIRE(push_frame(panel, gradient_frame(240, 240, PixelFormat::rgb565_be), 1));
  const uint64_t bytes = bus.counts().bytes - before.bytes;
  const uint64_t msgs = bus.counts().messages - before.messages;
  const uint64_t minimum = 240u * 240u * 2u + 11u;
  WARN("spidev full frame: " << bytes << " SPI bytes for " << minimum << " minimum in " << msgs << " SPI_IOC_MESSAGEs");
  CHECK(bytes == minimum);  // no overhead on the wire at all
  CHECK(msgs == 5 + (240u * 240u * 2u + 4095u) / 4096u);  // CASET, params, RASET, params, RAMWR + pixel chunks
  panel.set_dirty(Rect{100, 100, 20, 20});
  const auto b2 = bus.counts();
  REQUIRE(push_frame(panel, gradient_frame(240, 240, PixelFormat::rgb565_be, 2), 1));
  CHECK(bus.counts().bytes - b2.bytes == 20u * 20u * 2u + 11u);
}

TEST_CASE("spidev faults: clear status, next frame whole", "[spidev][fault]") {
  CHECK(errno_status(ENOENT) == BusStatus::absent);
  CHECK(errno_status(EACCES) == BusStatus::permission);
  CHECK(errno_status(ESHUTDOWN) == BusStatus::disconnected);
  CHECK(errno_status(ETIMEDOUT) == BusStatus::timeout);
  CHECK(errno_status(EMSGSIZE) == BusStatus::protocol);
  for (int mode = 0; mode < 2; ++mode) {
    DYNAMIC_SECTION((mode == 0 ? "ioctl fails in mid-frame" : "short transfer")) {
      VirtualClock clock;
      DcsPanelSim sim(glass_st7789_240x240());
      Wire wire(sim, clock);
      SpidevBus bus(wire, wire, clock, cfg4096());
      REQUIRE(bus.configure() == BusStatus::ok);
      DcsPanel panel(bus, kSt7789_240x240, 0);
      REQUIRE(panel.init() == BusStatus::ok);
      if (mode == 0) { wire.fail_in = 12; wire.fail_errno = ETIMEDOUT; }
      else { wire.fail_in = -1; }
      const auto a = gradient_frame(240, 240, PixelFormat::rgb565_be, 1);
      if (mode == 1) {
        // Send part of the frame, then make the next transfer short.
        FrameInfo info{240, 240, PixelFormat::rgb565_be, 1, a.stride};
        REQUIRE(panel.begin_frame(info));
        for (uint16_t y = 0; y < 100; ++y) REQUIRE(panel.write_lines(y, 1, a.line(y)));
        wire.short_next = true;
        bool ok = true;
        for (uint16_t y = 100; y < 240 && ok; ++y) ok = panel.write_lines(y, 1, a.line(y));
        panel.end_frame(ok);
        CHECK(panel.last_status() == BusStatus::short_write);
        CHECK(bus.last_error().find("of 4096 bytes") != std::string::npos);
      } else {
        CHECK_FALSE(push_frame(panel, a, 1));
        CHECK(panel.last_status() == BusStatus::timeout);
        CHECK(bus.last_error().find("SPI_IOC_MESSAGE") != std::string::npos);
      }
      const auto b = gradient_frame(240, 240, PixelFormat::rgb565_be, 2);
      REQUIRE(push_frame(panel, b, 1));
      CHECK(panel.last_status() == BusStatus::ok);
      const auto vis = sim.visible();
      size_t bad = 0;
      for (uint32_t y = 0; y < 240; ++y)
        for (uint32_t x = 0; x < 240; ++x)
          bad += vis[y * 240 + x] != rgb565_to_666(static_cast<uint16_t>((b.line(y)[2 * x] << 8) | b.line(y)[2 * x + 1]));
      CHECK(bad == 0);
    }
  }
}

TEST_CASE("spidev bufsiz comes from sysfs, 4096 when absent", "[spidev]") {
  const std::string path = std::string(FIXEL_BINARY_DIR) + "/h4_bufsiz_test.txt";
  {
    std::ofstream f(path);
    f << "65536\n";
  }
  CHECK(read_spidev_bufsiz(path) == 65536);
  std::remove(path.c_str());
  CHECK(read_spidev_bufsiz(path) == 4096);
}
