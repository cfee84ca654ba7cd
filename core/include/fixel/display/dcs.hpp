// fixel/display/dcs.hpp - MIPI DCS command codes and MADCTL bits.
//
// Owns: the constants shared by the DCS panel driver and its simulator
// (ST7789, ILI9341, ST7735, GC9A01 datasheets, "command list" chapters).
#pragma once
#include <stdint.h>

namespace fixel::display::dcs {

constexpr uint8_t NOP = 0x00;
constexpr uint8_t SWRESET = 0x01;
constexpr uint8_t SLPIN = 0x10;
constexpr uint8_t SLPOUT = 0x11;
constexpr uint8_t NORON = 0x13;
constexpr uint8_t INVOFF = 0x20;
constexpr uint8_t INVON = 0x21;
constexpr uint8_t GAMSET = 0x26;
constexpr uint8_t DISPOFF = 0x28;
constexpr uint8_t DISPON = 0x29;
constexpr uint8_t CASET = 0x2A;
constexpr uint8_t RASET = 0x2B;
constexpr uint8_t RAMWR = 0x2C;
constexpr uint8_t TEOFF = 0x34;
constexpr uint8_t TEON = 0x35;
constexpr uint8_t MADCTL = 0x36;
constexpr uint8_t IDMOFF = 0x38;
constexpr uint8_t IDMON = 0x39;
constexpr uint8_t COLMOD = 0x3A;
constexpr uint8_t RAMWRC = 0x3C;

// MADCTL (memory data access control) bits.
constexpr uint8_t MADCTL_MY = 0x80;   // row address order (mirror rows)
constexpr uint8_t MADCTL_MX = 0x40;   // column address order (mirror columns)
constexpr uint8_t MADCTL_MV = 0x20;   // row/column exchange
constexpr uint8_t MADCTL_ML = 0x10;   // vertical refresh order (scan only)
constexpr uint8_t MADCTL_BGR = 0x08;  // RGB/BGR order of the panel
constexpr uint8_t MADCTL_MH = 0x04;   // horizontal refresh order (scan only)

// COLMOD MCU-interface field (low nibble).
constexpr uint8_t COLMOD_16BIT = 0x55;  // RGB565, 2 bytes per pixel
constexpr uint8_t COLMOD_18BIT = 0x66;  // RGB666, 3 bytes per pixel

}  // namespace fixel::display::dcs
