// versatilepb board glue: the PL110 colour LCD controller at 0x10120000,
// scanning out a frame buffer of 16-bit RGB565 pixels (red in bits 15..11).
// QEMU's versatile PL110 shows RGB565 correctly only with the BGR bit (8) set
// in the control register; without it red and blue swap. Cross-only code.
#pragma once
#include <stdint.h>

namespace fw::versatilepb {

constexpr int kLcdWidth = 320;
constexpr int kLcdHeight = 240;

// Points the controller at `frame` (kLcdWidth * kLcdHeight pixels, 8-byte
// aligned) and turns the panel on: TFT, 16 bpp, power.
void pl110_init(const uint16_t* frame);

}  // namespace fw::versatilepb
