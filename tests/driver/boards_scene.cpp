// Every board of boards/boards.json that has a host path: a real scene
// (host_sim/scenes/s1-sphere.json, resized to the panel) rendered by the core
// straight into the board's panel driver, over the board's simulated link,
// must show exactly host_sim's render of the same scene (render_fixed), with
// no protocol error. Also: the table's declared offsets are the driver's, and
// a malformed table is rejected naming the key.
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "common/board_desc.hpp"
#include "fixel/display/dcs_panel.hpp"
#include "fixel/renderer.hpp"
#include "fixel_catch.hpp"
#include "show/simulated_board.hpp"
#include "src/core_scene.hpp"
#include "src/renderers.hpp"

using namespace fixel;
using namespace fixel::boards;

namespace {
std::string boards_file() { return std::string(FIXEL_SOURCE_DIR) + "/boards/boards.json"; }

// load_boards' error for a table with this text ("no error" when it loads).
std::string table_error(const std::string& text) {
  const std::string path = std::string(FIXEL_BINARY_DIR) + "/bad_boards_" + std::to_string(::getpid()) + ".json";
  std::ofstream(path) << text;
  std::string e = "no error";
  try {
    load_boards(path);
  } catch (const BoardError& x) {
    e = x.what();
  }
  std::remove(path.c_str());
  return e;
}
std::string scene_file() { return std::string(FIXEL_SOURCE_DIR) + "/host_sim/scenes/s1-sphere.json"; }
}  // namespace

TEST_CASE("boards.json loads and its DCS offsets are the driver's", "[boards]") {
  const auto t = load_boards(boards_file());
  for (const char* n : {"rpi-st7789-240x240", "rpi-ili9341-320x240", "ft232h-ili9341", "gud-display", "linux-fbdev",
                        "lm3s6965evb", "versatilepb", "microbit"}) {
    CHECK(t.count(n) == 1);
  }
  int dcs = 0;
  for (const auto& [name, d] : t) {
    const display::DcsPanelDesc* pd = display::find_dcs_panel(d.panel.c_str());
    if (!pd) continue;
    INFO(name);
    struct Null final : display::Bus {
      void write(display::Dc, display::Rate, const uint8_t*, size_t) override {}
      void set_reset(bool) override {}
      void delay_us(uint32_t) override {}
    } null;
    display::DcsPanel p(null, *pd, d.rotation);
    CHECK(p.x_offset() == d.x_offset);
    CHECK(p.y_offset() == d.y_offset);
    CHECK(p.width() == d.width);
    CHECK(p.height() == d.height);
    ++dcs;
  }
  CHECK(dcs >= 6);
}

TEST_CASE("a malformed board table names the key", "[boards]") {
  auto with = [](const std::string& text) { return table_error(text); };
  const std::string ok_board =
      R"("description": "x", "panel": "st7789-240x240", "transport": "ft232h", "rotation": 0, "format": "rgb565_be", "size": [240, 240], "offset": [0, 0])";
  CHECK(with(R"({"boards": {"b": {)" + ok_board + R"(, "ft232h": {"vid": "0403", "pid": "6014", "hz": 30000000}, "pins": {"dc": "ADBUS1", "reset": "none", "backlight": "none"}}}})")
            .find("boards.b.pins.dc: pin ADBUS1 is used by MPSSE SPI") != std::string::npos);
  CHECK(with(R"({"boards": {"b": {)" + ok_board + R"(, "ft232h": {"vid": "403", "pid": "6014", "hz": 30000000}, "pins": {"dc": "ADBUS4", "reset": "none", "backlight": "none"}}}})")
            .find("boards.b.ft232h.vid: expected 4 hex digits") != std::string::npos);
  CHECK(with(R"({"boards": {"b": {)" + ok_board + R"(, "colour": 1}}})").find("boards.b.colour: unknown key") != std::string::npos);
  CHECK(with(R"({"boards": {"b": {"description": "x"}}})").find("boards.b.panel: missing") != std::string::npos);
  CHECK(with("{not json").find("not valid JSON") != std::string::npos);
  const std::string mcu_board =
      R"("description": "x", "panel": "st7789-240x240", "transport": "mcu-spi", "rotation": 0, "format": "rgb565_be", "size": [240, 240], "offset": [0, 0])";
  CHECK(with(R"({"boards": {"b": {)" + mcu_board + "}}}").find("boards.b.mcu: missing") != std::string::npos);
  CHECK(with(R"({"boards": {"b": {)" + mcu_board + R"(, "mcu": {"cpu": "cortex-m3", "mhz": 50}}}})")
            .find("boards.b.mcu.bus_hz: missing") != std::string::npos);
  CHECK(with(R"({"boards": {"b": {)" + mcu_board + R"(, "mcu": {"cpu": "cortex-m3", "mhz": 50, "bus_hz": 8000000, "fpu": 1}}}})")
            .find("boards.b.mcu.fpu: unknown key") != std::string::npos);
}

TEST_CASE("a scene rendered into every board's driver shows exactly host_sim's render", "[boards][scene]") {
  const auto table = load_boards(boards_file());
  int boards_run = 0;
  for (const auto& [name, d] : table) {
    if (!d.host_transport() && d.panel != "ssd0323") continue;
    INFO("board " << name);
    auto sb = make_simulated_board(d);
    display::Panel& panel = sb->panel();
    REQUIRE(panel.init() == display::BusStatus::ok);
    host::LoadedScene ls = host::load_scene_and_meshes(scene_file());
    ls.scene.width = panel.width();
    ls.scene.height = panel.height();
    ls.scene.format = panel.format();
    const auto cs = host::make_core_scene(ls, panel.format());
    std::vector<uint8_t> arena(Renderer::arena_bytes(cs->limits));
    Renderer r(cs->limits, arena.data(), arena.size());
    REQUIRE(r.ok());
    RenderStats st{};
    REQUIRE(r.render(cs->scene, cs->target, panel, &st));
    CHECK(st.pixels_covered > 100);
    const host::RenderOutput want = host::render_fixed(ls, panel.format());
    const auto shown = sb->shown_frame();
    REQUIRE(shown.size() == want.packed.size());
    size_t bad = 0;
    for (size_t i = 0; i < shown.size(); ++i) bad += shown[i] != want.packed[i];
    CHECK(bad == 0);
    CHECK(sb->errors().empty());
    CHECK(sb->display_problem() == "");
    ++boards_run;
  }
  CHECK(boards_run >= 10);
}

TEST_CASE("board fields a driver cannot honour are refused naming the board and the field", "[boards]") {
  auto with = [](const std::string& panel, const std::string& fields) {
    return table_error(R"({"boards": {"b": {"description": "x", "panel": ")" + panel +
                       R"(", "transport": "spidev", "spidev": {"device": "/dev/spidev0.0", "gpiochip": "gpiochip0", "mode": 0, "hz": 8000000, "command_hz": 8000000}, "pins": {"dc": 24, "reset": 25, "backlight": -1}, )" +
                       fields + "}}}");
  };
  const std::string ssd = R"("format": "mono1", "size": [128, 64], "offset": [0, 0])";
  CHECK(with("ssd1306-128x64", R"("rotation": 1, )" + ssd)
            .find("boards.b.rotation: 1 is not supported by panel ssd1306-128x64 (supported: 0, 2)") != std::string::npos);
  CHECK(with("ssd1306-128x64", R"("rotation": 2, )" + ssd) == "no error");
  CHECK(with("st7735-128x160", R"("rotation": 0, "format": "rgb565_be", "size": [128, 160], "offset": [2, 1])") == "no error");
  CHECK(with("st7735-128x160", R"("rotation": 0, "format": "rgb565_be", "size": [128, 160], "offset": [1, 2])")
            .find("boards.b.offset: [1, 2] is not the window offset of panel st7735-128x160 at rotation 0: [2, 1]") !=
        std::string::npos);
  CHECK(with("st7789-240x240", R"("rotation": 0, "format": "rgb565_be", "size": [240, 321], "offset": [0, 0])")
            .find("boards.b.size: [240, 321] is not the size of panel st7789-240x240 at rotation 0: [240, 240]") !=
        std::string::npos);
  CHECK(with("st7789-240x240", R"("rotation": 0, "format": "rgb565_be", "size": [0, 0], "offset": [0, 0])")
            .find("boards.b.size: [0, 0] is not the size") != std::string::npos);
  CHECK(with("ili9341-240x320", R"("rotation": 1, "format": "rgb565_be", "size": [320, 240], "offset": [0, 0])") == "no error");
  for (const char* f : {"mono1", "rgb888", "grey4", "rgb565_le"}) {
    INFO(f);
    CHECK(with("st7789-240x240", std::string(R"("rotation": 0, "format": ")") + f + R"(", "size": [240, 240], "offset": [0, 0])")
              .find(std::string("boards.b.format: ") + f + " is not supported by panel st7789-240x240 (supported: rgb565_be, rgb666)") !=
          std::string::npos);
  }
  CHECK(with("st7789-240x240", R"("rotation": 0, "format": "rgb666", "size": [240, 240], "offset": [0, 0])") == "no error");
  // An unknown panel lists the known ones.
  const std::string e = with("st7796-320x480", R"("rotation": 0, "format": "rgb565_be", "size": [320, 480], "offset": [0, 0])");
  CHECK(e.find("boards.b.panel: unknown panel 'st7796-320x480' (known: ") != std::string::npos);
  CHECK(e.find("st7789-240x240") != std::string::npos);
  CHECK(e.find("ssd1306-128x64") != std::string::npos);
}
