// lm3s6965evb board glue: the SSD0323 OLED's bus. The OLED hangs off SSI0, a
// PL022 at 0x40008000, with its D/C line on GPIO port C pin 7 (PL061 at
// 0x40006000; high = data). The OLED chip select (GPIO D0) is high from reset
// and left alone. Cross-only code: compiled from firmware/CMakeLists.txt.
#pragma once
#include <stddef.h>
#include <stdint.h>

namespace fw::lm3s {

// Clocks SSI0 and GPIO C (RCGC1/RCGC2), makes C7 an output, and sets up
// SSI0 as SPI mode 0, 8-bit frames, master.
void oled_bus_init();

// Sends n bytes with D/C low (command) or high (data). Waits until the PL022
// is idle before switching D/C, so that a byte is never sent with the wrong
// D/C level, and drains the receive FIFO after every byte: the PL022 stops
// shifting once its 8-entry receive FIFO is full.
void oled_write(bool data, const uint8_t* bytes, size_t n);

}  // namespace fw::lm3s
