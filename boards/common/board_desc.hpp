// boards/common/board_desc.hpp - the declarative board table (boards/boards.json).
//
// Owns: BoardDesc (panel, transport, pins, speed, size, offsets, rotation,
// per-transport settings) and the strict loader: unknown keys, wrong types and
// out-of-range values are errors that name the file and the key path.
#pragma once
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>

#include "fixel/pixel_format.hpp"

namespace fixel::boards {

struct BoardError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct BoardDesc {
  std::string name, description;
  std::string panel;      // "st7789-240x240", "ssd1351-128x128", "ssd0323", "ssd1306-128x64", "gud", "fbdev", ...
  std::string transport;  // "spidev", "ft232h", "gud", "fbdev", or "mcu-*" (an MCU drives the panel)
  uint8_t rotation = 0;
  std::string format;     // pixel format name, or "native"
  uint16_t width = 0, height = 0, x_offset = 0, y_offset = 0;
  // spidev
  std::string spi_device, gpiochip;
  uint8_t spi_mode = 0;
  uint32_t hz = 0, command_hz = 0;
  int dc = -1, reset = -1, backlight = -1;  // GPIO line offsets, or FT232H pin numbers (0..15)
  // usb (ft232h, gud)
  uint16_t vid = 0, pid = 0;
  std::string serial;
  // fbdev
  std::string fb_device;
  uint16_t fb_x = 0, fb_y = 0;
  // "mcu" (optional; required for mcu-spi): the microcontroller that renders on this board,
  // for fixel-show --sim's estimate (fixel-sim estimate): its core ("cortex-m0plus",
  // "cortex-m3", "cortex-m4", "rv32imc"; checked by the estimate), core clock, and panel
  // bus clock (mcu-spi: bus_hz is also hz; otherwise it defaults to hz).
  std::string mcu_cpu;
  uint32_t mcu_mhz = 0, mcu_bus_hz = 0;

  bool host_transport() const { return transport == "spidev" || transport == "ft232h" || transport == "gud" || transport == "fbdev"; }
};

// Loads every board of a boards.json file. Throws BoardError.
std::map<std::string, BoardDesc> load_boards(const std::string& path);
// The table shipped in the source tree (path compiled in), or $FIXEL_BOARDS.
std::string default_boards_path();
// "ADBUS4" -> 4, "ACBUS0" -> 8, "none" -> -1; throws on anything else.
int ft232h_pin(const std::string& s);

}  // namespace fixel::boards
