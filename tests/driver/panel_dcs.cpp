// MIPI DCS panels (ST7789, ILI9341, ST7735, GC9A01) through the driver into the
// panel simulator: every panel x rotation x colour mode must show exactly the
// frame that was rendered, with no protocol error; partial updates touch only
// their rectangle; protocol faults are flagged by the simulator.
#include <string>

#include "devsim/dcs_panel_sim.hpp"
#include "devsim/spi_device.hpp"
#include "driver_support.hpp"
#include "fixel/display/dcs.hpp"
#include "fixel/display/dcs_panel.hpp"
#include "fixel_catch.hpp"

using namespace fixel;
using namespace fixel::display;
using namespace fixel::devsim;
using fixel::testing::gradient_frame;
using fixel::testing::push_frame;
using fixel::testing::rotate_to_glass;
using fixel::testing::TestFrame;

namespace {
struct Case {
  const DcsPanelDesc* desc;
  DcsGlass (*glass)();
};
const Case kCases[] = {
    {&kSt7789_240x240, glass_st7789_240x240}, {&kSt7789_240x320, glass_st7789_240x320},
    {&kIli9341_240x320, glass_ili9341_240x320}, {&kSt7735_128x160, glass_st7735_128x160},
    {&kGc9a01_240x240, glass_gc9a01_240x240},
};

Rgb666 expected_pixel(const TestFrame& t, uint32_t x, uint32_t y) {
  const uint8_t* p = t.line(y);
  if (t.format == PixelFormat::rgb666) {
    return Rgb666{static_cast<uint8_t>(p[3 * x] >> 2), static_cast<uint8_t>(p[3 * x + 1] >> 2),
                  static_cast<uint8_t>(p[3 * x + 2] >> 2)};
  }
  return rgb565_to_666(static_cast<uint16_t>((p[2 * x] << 8) | p[2 * x + 1]));
}

// Count of glass pixels that differ from the frame, rotated.
size_t mismatches(const DcsPanelSim& sim, const TestFrame& t, uint8_t rot) {
  const auto vis = sim.visible();
  const DcsGlass& g = sim.glass();
  size_t bad = 0;
  for (uint32_t y = 0; y < t.h; ++y) {
    for (uint32_t x = 0; x < t.w; ++x) {
      const auto pos = rotate_to_glass(x, y, rot, g.w, g.h);
      if (vis[pos.v * g.w + pos.u] != expected_pixel(t, x, y)) ++bad;
    }
  }
  return bad;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& e : v) s += e + "; ";
  return s;
}
}  // namespace

TEST_CASE("every DCS panel and rotation shows the rendered frame exactly", "[dcs]") {
  for (const Case& c : kCases) {
    for (uint8_t rot = 0; rot < 4; ++rot) {
      for (PixelFormat f : {PixelFormat::rgb565_be, PixelFormat::rgb666}) {
        INFO(c.desc->name << " rotation " << int(rot) << " " << pixel_format_name(f));
        DcsPanelSim sim(c.glass());
        SimBus bus(sim);
        DcsPanel panel(bus, *c.desc, rot, f);
        REQUIRE(panel.init() == BusStatus::ok);
        const bool odd = (rot & 1) != 0;
        REQUIRE(panel.width() == (odd ? c.desc->glass_h : c.desc->glass_w));
        REQUIRE(panel.height() == (odd ? c.desc->glass_w : c.desc->glass_h));
        const TestFrame t = gradient_frame(panel.width(), panel.height(), f, rot + 1u);
        REQUIRE(push_frame(panel, t, static_cast<uint16_t>(1 + rot * 3)));
        CHECK(sim.errors().empty());
        INFO(joined(sim.errors()));
        CHECK(sim.display_problem() == "");
        CHECK(mismatches(sim, t, rot) == 0);
        CHECK(sim.colmod() == (f == PixelFormat::rgb666 ? 0x66 : 0x55));
      }
    }
  }
}

TEST_CASE("ST7789 240x240 needs the 80-line offset in rotations 2 and 3", "[dcs]") {
  DcsPanelSim sim(glass_st7789_240x240());
  SimBus bus(sim);
  DcsPanel r0(bus, kSt7789_240x240, 0), r1(bus, kSt7789_240x240, 1), r2(bus, kSt7789_240x240, 2),
      r3(bus, kSt7789_240x240, 3);
  CHECK((r0.x_offset() == 0 && r0.y_offset() == 0));
  CHECK((r1.x_offset() == 0 && r1.y_offset() == 0));
  CHECK((r2.x_offset() == 0 && r2.y_offset() == 80));
  CHECK((r3.x_offset() == 80 && r3.y_offset() == 0));
  CHECK(r2.madctl() == (dcs::MADCTL_MX | dcs::MADCTL_MY));
}

TEST_CASE("a partial update changes only its rectangle", "[dcs]") {
  for (uint8_t rot = 0; rot < 4; ++rot) {
    INFO("rotation " << int(rot));
    DcsPanelSim sim(glass_st7789_240x240());
    SimBus bus(sim);
    DcsPanel panel(bus, kSt7789_240x240, rot);
    REQUIRE(panel.init() == BusStatus::ok);
    const TestFrame a = gradient_frame(240, 240, PixelFormat::rgb565_be, 1);
    const TestFrame b = gradient_frame(240, 240, PixelFormat::rgb565_be, 2);
    REQUIRE(push_frame(panel, a, 8));
    bus.reset_counts();
    const Rect dirty{37, 50, 61, 23};
    panel.set_dirty(dirty);
    REQUIRE(push_frame(panel, b, 8));
    CHECK(sim.errors().empty());
    // Exactly the rectangle's pixels went out, plus CASET/RASET/RAMWR.
    CHECK(bus.counts().pixel_bytes == uint64_t(61) * 23 * 2);
    CHECK(bus.counts().command_bytes == 3);
    CHECK(bus.counts().data_bytes == 8);
    const auto vis = sim.visible();
    size_t bad = 0;
    for (uint32_t y = 0; y < 240; ++y) {
      for (uint32_t x = 0; x < 240; ++x) {
        const bool in = x >= dirty.x && x < dirty.x + dirty.w && y >= dirty.y && y < dirty.y + dirty.h;
        const auto pos = rotate_to_glass(x, y, rot, 240, 240);
        if (vis[pos.v * 240 + pos.u] != expected_pixel(in ? b : a, x, y)) ++bad;
      }
    }
    CHECK(bad == 0);
    // The dirty rectangle applies to one frame only.
    bus.reset_counts();
    REQUIRE(push_frame(panel, a, 8));
    CHECK(bus.counts().pixel_bytes == uint64_t(240) * 240 * 2);
  }
}

TEST_CASE("the panel simulator flags protocol errors", "[dcs][sim]") {
  using display::Dc;
  using display::Rate;
  auto fresh = [](DcsPanelSim& sim, SimBus& bus) {
    bus.set_reset(true);
    bus.delay_us(20);
    bus.set_reset(false);
    bus.delay_ms(120);
    (void)sim;
  };
  const uint8_t px[4] = {1, 2, 3, 4};
  SECTION("pixel data before RAMWR") {
    DcsPanelSim sim(glass_st7789_240x240());
    SimBus bus(sim);
    fresh(sim, bus);
    bus.write(Dc::data, Rate::pixel, px, 4);
    REQUIRE(sim.errors().size() == 1);
    CHECK(sim.errors()[0].find("before RAMWR") != std::string::npos);
  }
  SECTION("data after a command without parameters") {
    DcsPanelSim sim(glass_st7789_240x240());
    SimBus bus(sim);
    fresh(sim, bus);
    send_command(bus, dcs::DISPON, px, 2, Dc::data);
    REQUIRE_FALSE(sim.errors().empty());
    CHECK(sim.errors()[0].find("0x29") != std::string::npos);
  }
  SECTION("wrong parameter count") {
    DcsPanelSim sim(glass_st7789_240x240());
    SimBus bus(sim);
    fresh(sim, bus);
    send_command(bus, dcs::CASET, px, 3, Dc::data);
    send_command(bus, dcs::NOP, nullptr, 0, Dc::data);
    REQUIRE(sim.errors().size() == 1);
    CHECK(sim.errors()[0].find("got 3 parameter(s), expects 4") != std::string::npos);
  }
  SECTION("window outside the RAM") {
    DcsPanelSim sim(glass_st7789_240x240());
    SimBus bus(sim);
    fresh(sim, bus);
    const uint8_t cas[4] = {0, 0, 0x01, 0x00};  // columns 0..256 of 240
    send_command(bus, dcs::CASET, cas, 4, Dc::data);
    send_command(bus, dcs::RAMWR, nullptr, 0, Dc::data);
    REQUIRE(sim.errors().size() == 1);
    CHECK(sim.errors()[0].find("outside the 240x320 RAM") != std::string::npos);
  }
  SECTION("commands before the reset delay") {
    DcsPanelSim sim(glass_st7789_240x240());
    SimBus bus(sim);
    bus.set_reset(true);
    bus.delay_us(20);
    bus.set_reset(false);
    bus.delay_ms(1);
    send_command(bus, dcs::SLPOUT, nullptr, 0, Dc::data);
    REQUIRE(sim.errors().size() == 2);  // before the 5 ms, and SLPOUT before 120 ms
    CHECK(sim.errors()[0].find("before the reset/wake delay") != std::string::npos);
    CHECK(sim.errors()[1].find("SLPOUT sooner than 120 ms") != std::string::npos);
  }
  SECTION("a panel that was never woken up shows nothing") {
    DcsPanelSim sim(glass_st7789_240x240());
    SimBus bus(sim);
    fresh(sim, bus);
    CHECK(sim.display_problem().find("sleep") != std::string::npos);
  }
  SECTION("without INVON an IPS glass shows inverted colours") {
    // An init sequence that forgets INVON on an IPS panel: the image is wrong.
    static const uint8_t no_inv[] = {0x01, 0, 0, 1, 150, 0x11, 0, 0, 1, 120, 0x29, 0};
    DcsPanelSim sim(glass_st7789_240x240());
    SimBus bus(sim);
    DcsPanel panel(bus, kSt7789_240x240, 0, PixelFormat::rgb565_be, init_seq(no_inv));
    REQUIRE(panel.init() == BusStatus::ok);
    const TestFrame t = gradient_frame(240, 240, PixelFormat::rgb565_be);
    REQUIRE(push_frame(panel, t));
    CHECK(sim.errors().empty());
    CHECK(mismatches(sim, t, 0) > 50000);
  }
}

TEST_CASE("the controller wraps the address counter inside the window", "[dcs][sim]") {
  DcsPanelSim sim(glass_st7789_240x240());
  SimBus bus(sim);
  DcsPanel panel(bus, kSt7789_240x240, 0);
  REQUIRE(panel.init() == BusStatus::ok);
  // A 2x2 window fed 6 pixels: the last two wrap back to the window's first row.
  panel.set_window(10, 20, 11, 21);
  const uint8_t px[12] = {0xF8, 0, 0x07, 0xE0, 0, 0x1F, 0xFF, 0xFF, 0x08, 0x41, 0x10, 0x82};
  bus.write(Dc::data, Rate::pixel, px, sizeof px);
  const auto vis = sim.visible();
  CHECK(vis[20 * 240 + 10] == rgb565_to_666(0x0841));
  CHECK(vis[20 * 240 + 11] == rgb565_to_666(0x1082));
  CHECK(vis[21 * 240 + 10] == rgb565_to_666(0x001F));
  CHECK(vis[21 * 240 + 11] == rgb565_to_666(0xFFFF));
  CHECK(sim.errors().empty());
}

TEST_CASE("frames of the wrong size or format are refused", "[dcs]") {
  DcsPanelSim sim(glass_ili9341_240x320());
  SimBus bus(sim);
  DcsPanel panel(bus, kIli9341_240x320, 1);
  REQUIRE(panel.init() == BusStatus::ok);
  CHECK_FALSE(push_frame(panel, gradient_frame(240, 320, PixelFormat::rgb565_be)));  // rotated: 320x240
  CHECK_FALSE(push_frame(panel, gradient_frame(320, 240, PixelFormat::rgb888)));
  CHECK(push_frame(panel, gradient_frame(320, 240, PixelFormat::rgb565_be)));
  CHECK(sim.errors().empty());
}

TEST_CASE("a frame after a failed one is whole", "[dcs][fault]") {
  DcsPanelSim sim(glass_st7789_240x240());
  SimBus bus(sim);
  DcsPanel panel(bus, kSt7789_240x240, 1);
  REQUIRE(panel.init() == BusStatus::ok);
  const TestFrame a = gradient_frame(240, 240, PixelFormat::rgb565_be, 5);
  bus.fail_after(40001, BusStatus::disconnected);  // mid-frame, mid-pixel
  CHECK_FALSE(push_frame(panel, a, 4));
  CHECK(panel.last_status() == BusStatus::disconnected);
  bus.heal();
  bus.clear_status();
  const TestFrame b = gradient_frame(240, 240, PixelFormat::rgb565_be, 6);
  sim.clear_errors();
  REQUIRE(push_frame(panel, b, 4));
  CHECK(panel.last_status() == BusStatus::ok);
  CHECK(mismatches(sim, b, 1) == 0);
}
