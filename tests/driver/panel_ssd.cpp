// SSD1351 (RGB565 OLED, four rotations), SSD0323 (grey4, the lm3s6965evb
// OLED) and SSD1306 (mono, rotations 0 and 2) through their drivers into the
// simulators: the visible image must equal the frame, with no protocol error.
#include <string>

#include "devsim/spi_device.hpp"
#include "devsim/ssd0323_sim.hpp"
#include "devsim/ssd1306_sim.hpp"
#include "devsim/ssd1351_sim.hpp"
#include "driver_support.hpp"
#include "fixel/display/ssd0323.hpp"
#include "fixel/display/ssd1306.hpp"
#include "fixel/display/ssd1351.hpp"
#include "fixel_catch.hpp"

using namespace fixel;
using namespace fixel::display;
using namespace fixel::devsim;
using fixel::testing::gradient_frame;
using fixel::testing::push_frame;
using fixel::testing::rotate_to_glass;
using fixel::testing::TestFrame;

TEST_CASE("SSD1351 shows the frame in every rotation", "[ssd1351]") {
  for (uint8_t rot = 0; rot < 4; ++rot) {
    INFO("rotation " << int(rot));
    Ssd1351Sim sim;
    SimBus bus(sim);
    Ssd1351Panel panel(bus, rot);
    REQUIRE(panel.init() == BusStatus::ok);
    const TestFrame t = gradient_frame(128, 128, PixelFormat::rgb565_be, rot);
    REQUIRE(push_frame(panel, t, 3));
    INFO((sim.errors().empty() ? std::string() : sim.errors()[0]));
    CHECK(sim.errors().empty());
    CHECK(sim.display_problem() == "");
    const auto vis = sim.visible();
    size_t bad = 0;
    for (uint32_t y = 0; y < 128; ++y)
      for (uint32_t x = 0; x < 128; ++x) {
        const auto p = rotate_to_glass(x, y, rot, 128, 128);
        const uint16_t want = static_cast<uint16_t>((t.line(y)[2 * x] << 8) | t.line(y)[2 * x + 1]);
        if (vis[p.v * 128 + p.u] != want) ++bad;
      }
    CHECK(bad == 0);
  }
}

TEST_CASE("SSD1351 partial update and the command lock", "[ssd1351]") {
  Ssd1351Sim sim;
  SimBus bus(sim);
  Ssd1351Panel panel(bus, 1);
  REQUIRE(panel.init() == BusStatus::ok);
  const TestFrame a = gradient_frame(128, 128, PixelFormat::rgb565_be, 1);
  const TestFrame b = gradient_frame(128, 128, PixelFormat::rgb565_be, 2);
  REQUIRE(push_frame(panel, a));
  panel.set_dirty(Rect{5, 100, 50, 28});
  bus.reset_counts();
  REQUIRE(push_frame(panel, b));
  CHECK(bus.counts().pixel_bytes == 50u * 28u * 2u);
  const auto vis = sim.visible();
  size_t bad = 0;
  for (uint32_t y = 0; y < 128; ++y)
    for (uint32_t x = 0; x < 128; ++x) {
      const bool in = x >= 5 && x < 55 && y >= 100;
      const TestFrame& t = in ? b : a;
      const auto p = rotate_to_glass(x, y, 1, 128, 128);
      if (vis[p.v * 128 + p.u] != ((t.line(y)[2 * x] << 8) | t.line(y)[2 * x + 1])) ++bad;
    }
  CHECK(bad == 0);
  CHECK(sim.errors().empty());

  // A locked controller refuses the protected commands.
  Ssd1351Sim sim2;
  SimBus bus2(sim2);
  bus2.set_reset(true);
  bus2.set_reset(false);
  bus2.delay_ms(2);
  const uint8_t v = 0xF1;
  send_command(bus2, 0xB3, &v, 1, Dc::data);
  REQUIRE(sim2.errors().size() == 1);
  CHECK(sim2.errors()[0].find("locked") != std::string::npos);
}

TEST_CASE("SSD0323 shows the grey4 frame byte for byte", "[ssd0323]") {
  Ssd0323Sim sim;
  SimBus bus(sim);
  Ssd0323Panel panel(bus);
  REQUIRE(panel.init() == BusStatus::ok);
  const TestFrame t = gradient_frame(128, 64, PixelFormat::grey4, 3);
  REQUIRE(push_frame(panel, t, 2));
  CHECK(sim.errors().empty());
  CHECK(sim.display_problem() == "");
  const auto vis = sim.visible();
  size_t bad = 0;
  for (uint32_t y = 0; y < 64; ++y)
    for (uint32_t i = 0; i < 64; ++i) bad += vis[y * 64 + i] != t.line(y)[i];
  CHECK(bad == 0);

  // Partial update with an odd x: widened to whole bytes, nothing else touched.
  const TestFrame u = gradient_frame(128, 64, PixelFormat::grey4, 9);
  panel.set_dirty(Rect{7, 10, 10, 5});  // pixels 7..16 -> bytes 3..8
  bus.reset_counts();
  REQUIRE(push_frame(panel, u));
  CHECK(bus.counts().pixel_bytes == 6u * 5u);
  const auto vis2 = sim.visible();
  bad = 0;
  for (uint32_t y = 0; y < 64; ++y)
    for (uint32_t i = 0; i < 64; ++i) {
      const bool in = y >= 10 && y < 15 && i >= 3 && i <= 8;
      bad += vis2[y * 64 + i] != (in ? u : t).line(y)[i];
    }
  CHECK(bad == 0);
  CHECK(sim.errors().empty());
}

TEST_CASE("SSD0323 simulator flags what QEMU silently accepts", "[ssd0323][sim]") {
  Ssd0323Sim sim;
  SimBus bus(sim);
  const uint8_t bad_col[2] = {10, 70};
  send_command(bus, 0x15, bad_col, 2, Dc::command);
  const uint8_t unknown = 0x42;
  bus.write(Dc::command, Rate::control, &unknown, 1);
  REQUIRE(sim.errors().size() == 2);
  CHECK(sim.errors()[0].find("column window") != std::string::npos);
  CHECK(sim.errors()[1].find("unknown command 0x42") != std::string::npos);
}

TEST_CASE("SSD1306 shows the mono frame in rotations 0 and 2", "[ssd1306]") {
  for (unsigned rows : {64u, 32u}) {
    for (uint8_t rot : {uint8_t(0), uint8_t(2)}) {
      INFO(rows << " rows, rotation " << int(rot));
      Ssd1306Sim sim(rows);
      SimBus bus(sim);
      Ssd1306Panel panel(bus, rot, static_cast<uint16_t>(rows));
      REQUIRE(panel.init() == BusStatus::ok);
      const TestFrame t = gradient_frame(128, static_cast<uint16_t>(rows), PixelFormat::mono1, rot + rows);
      REQUIRE(push_frame(panel, t, 5));
      CHECK(sim.errors().empty());
      CHECK(sim.display_problem() == "");
      const auto vis = sim.visible();
      size_t bad = 0, lit = 0;
      for (uint32_t y = 0; y < rows; ++y)
        for (uint32_t x = 0; x < 128; ++x) {
          const auto p = rotate_to_glass(x, y, rot, 128, rows);
          const uint8_t want = (t.line(y)[x / 8] >> (7 - x % 8)) & 1u;
          lit += want;
          bad += vis[p.v * 128 + p.u] != want;
        }
      CHECK(bad == 0);
      CHECK(lit > rows * 16);  // the pattern is not blank
    }
  }
}

TEST_CASE("SSD1306 partial update is widened to pages", "[ssd1306]") {
  Ssd1306Sim sim;
  SimBus bus(sim);
  Ssd1306Panel panel(bus, 0);
  REQUIRE(panel.init() == BusStatus::ok);
  const TestFrame a = gradient_frame(128, 64, PixelFormat::mono1, 1);
  const TestFrame b = gradient_frame(128, 64, PixelFormat::mono1, 2);
  REQUIRE(push_frame(panel, a));
  panel.set_dirty(Rect{20, 13, 30, 6});  // rows 13..18 -> pages 1..2
  bus.reset_counts();
  REQUIRE(push_frame(panel, b));
  CHECK(bus.counts().pixel_bytes == 30u * 2u);
  const auto vis = sim.visible();
  size_t bad = 0;
  for (uint32_t y = 0; y < 64; ++y)
    for (uint32_t x = 0; x < 128; ++x) {
      const bool in = x >= 20 && x < 50 && y >= 8 && y < 24;
      const TestFrame& t = in ? b : a;
      bad += vis[y * 128 + x] != ((t.line(y)[x / 8] >> (7 - x % 8)) & 1u);
    }
  CHECK(bad == 0);
  CHECK(sim.errors().empty());
}
