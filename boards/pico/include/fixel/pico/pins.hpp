// The wiring and clocks of a Pico driving a DCS panel (ST7789...) on SPI0, as fixel_pico's
// SpiBus and St7789Display use them. `Pins{}` is the wiring of boards/pico/README.md; give
// another Pins to the display for another wiring. The display prints the pins over UART0 at
// start-up ("FIXEL PICO pins ..."), and the emulator harness (tests/rp2040/run.mjs) reads
// them from there, so the Pins the firmware uses are their only source.
#pragma once
#include <stdint.h>

namespace fixel::pico {

struct Pins {
  uint8_t sck = 18;        // SPI0 SCK  -> panel SCL
  uint8_t tx = 19;         // SPI0 TX   -> panel SDA (MOSI)
  uint8_t cs = 17;         // plain GPIO, held low (panels without CS: leave open)
  uint8_t dc = 20;         // D/C: low = command, high = data
  uint8_t reset = 21;      // RES, active low
  uint8_t backlight = 22;  // BLK, high = on
  uint8_t frame = 15;      // high while a frame is rendered and sent (scope / harness)
  uint8_t wait = 14;       // high while the CPU waits for the SPI link or a line buffer
};

// clk_sys 133 MHz (PLL_SYS: 12 MHz * 133 / 6 / 2); clk_peri 125 MHz from PLL_USB
// (12 MHz * 125 / 6 / 2), so that SPI0 runs at clk_peri / 2 = 62.5 MHz, the ST7789's
// fastest write clock. USB, the ADC and the RTC, which also hang on PLL_USB, are not used;
// their clocks are stopped (clocks.hpp).
inline constexpr uint32_t kSysHz = 133000000;
inline constexpr uint32_t kPeriHz = 125000000;
inline constexpr uint32_t kSpiHz = 62500000;

}  // namespace fixel::pico
