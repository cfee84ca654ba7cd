// fixel-show's command line: missing options and bad values exit 2 (not CLI11's own
// codes such as 106) with one message, a wrong board name lists the boards, and a
// board table naming a panel no driver has lists the valid panels; --sim prints
// no host frame rate as a board's.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>

#include "fixel_catch.hpp"

namespace {

struct Run {
  int rc;
  std::string out;  // stdout and stderr together
};

Run show(const std::string& args) {
  const std::string cmd = std::string(FIXEL_SHOW_EXE) + " " + args + " 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::string out;
  std::array<char, 4096> buf{};
  for (size_t n; (n = std::fread(buf.data(), 1, buf.size(), p)) > 0;) out.append(buf.data(), n);
  const int st = ::pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

const std::string kScene = std::string(FIXEL_SOURCE_DIR) + "/host_sim/scenes/s1-sphere.json";

}  // namespace

TEST_CASE("fixel-show: missing or bad options exit 2 with one message", "[show]") {
  Run r = show("");
  CHECK(r.rc == 2);
  CHECK(r.out.find("--board") != std::string::npos);
  r = show("--board rpi-st7789-240x240");
  CHECK(r.rc == 2);
  CHECK(r.out.find("--scene") != std::string::npos);
  r = show("--frames 0 --board rpi-st7789-240x240 --scene " + kScene);
  CHECK(r.rc == 2);
  r = show("--no-such-option");
  CHECK(r.rc == 2);
  r = show("--help");
  CHECK(r.rc == 0);
  CHECK(r.out.find("Examples:") != std::string::npos);
}

TEST_CASE("fixel-show: a wrong board name lists the boards, a wrong panel lists the panels", "[show]") {
  Run r = show("--sim --board rpi-st7789 --scene " + kScene);
  CHECK(r.rc == 2);
  CHECK(r.out.find("unknown board 'rpi-st7789'") != std::string::npos);
  CHECK(r.out.find("rpi-st7789-240x240") != std::string::npos);
  const std::string table = std::string(FIXEL_BINARY_DIR) + "/show_cli_boards.json";
  std::ofstream(table) << R"({"boards": {"b": {"description": "x", "panel": "st7789-240x241", "transport": "spidev",
    "spidev": {"device": "/dev/spidev0.0", "gpiochip": "gpiochip0", "mode": 0, "hz": 8000000, "command_hz": 8000000},
    "pins": {"dc": 24, "reset": 25, "backlight": -1}, "rotation": 0, "format": "rgb565_be", "size": [240, 240], "offset": [0, 0]}}})";
  r = show("--sim --board b --scene " + kScene + " --boards-file " + table);
  std::remove(table.c_str());
  CHECK(r.rc == 2);
  CHECK(r.out.find("boards.b.panel: unknown panel 'st7789-240x241' (known: ") != std::string::npos);
  CHECK(r.out.find("gc9a01-240x240") != std::string::npos);
}

TEST_CASE("fixel-show --sim: an SSD1306 at rotation 1 is refused, not run as '0 failed'", "[show]") {
  const std::string table = std::string(FIXEL_BINARY_DIR) + "/show_cli_ssd.json";
  std::ofstream(table) << R"({"boards": {"oled": {"description": "x", "panel": "ssd1306-128x64", "transport": "spidev",
    "spidev": {"device": "/dev/spidev0.0", "gpiochip": "gpiochip0", "mode": 0, "hz": 8000000, "command_hz": 8000000},
    "pins": {"dc": 24, "reset": 25, "backlight": -1}, "rotation": 1, "format": "mono1", "size": [128, 64], "offset": [0, 0]}}})";
  const Run r = show("--sim --frames 1 --board oled --scene " + kScene + " --boards-file " + table);
  std::remove(table.c_str());
  CHECK(r.rc == 2);
  CHECK(r.out.find("boards.oled.rotation: 1 is not supported by panel ssd1306-128x64") != std::string::npos);
}

TEST_CASE("fixel-show --sim: no host fps as the device's, and an unknown MCU core is named", "[show]") {
  Run r = show("--sim --frames 1 --board rpi-st7789-240x240 --scene " + kScene);
  CHECK(r.rc == 0);
  CHECK(r.out.find("names no MCU") != std::string::npos);
  CHECK(r.out.find("which is not the device's") != std::string::npos);
  CHECK(r.out.find(" fps\n") == std::string::npos);  // the old "... = N fps" line
  // An MCU board naming a core the estimate does not emulate.
  const std::string table = std::string(FIXEL_BINARY_DIR) + "/show_cli_mcu.json";
  std::ofstream(table) << R"({"boards": {"m": {"description": "x", "panel": "st7789-240x240", "transport": "mcu-spi",
    "mcu": {"cpu": "cortex-m7", "mhz": 100, "bus_hz": 8000000},
    "rotation": 0, "format": "rgb565_be", "size": [240, 240], "offset": [0, 0]}}})";
  r = show("--sim --frames 1 --board m --scene " + kScene + " --boards-file " + table);
  std::remove(table.c_str());
  CHECK(r.rc == 2);
  CHECK(r.out.find("boards.m.mcu.cpu: unknown core 'cortex-m7'") != std::string::npos);
}
