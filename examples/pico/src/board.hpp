// The example's wiring and clocks (see ../README.md for the table). The firmware prints
// these pins over UART0 at start-up ("FIXEL PICO pins ..."), and the emulator harness
// (tests/rp2040/run.mjs) reads them from there, so this header is their only source.
#pragma once
#include <stdint.h>

namespace fixel_pico::board {

inline constexpr unsigned kSpiSck = 18;   // SPI0 SCK  -> panel SCL
inline constexpr unsigned kSpiTx = 19;    // SPI0 TX   -> panel SDA (MOSI)
inline constexpr unsigned kCs = 17;       // plain GPIO, held low (panels without CS: leave open)
inline constexpr unsigned kDc = 20;       // D/C: low = command, high = data
inline constexpr unsigned kReset = 21;    // RES, active low
inline constexpr unsigned kBacklight = 22;  // BLK, high = on
inline constexpr unsigned kFramePin = 15;   // high while a frame is rendered and sent (scope / harness)
inline constexpr unsigned kWaitPin = 14;    // high while the CPU waits for the SPI link or a line buffer

// clk_sys 133 MHz (PLL_SYS: 12 MHz * 133 / 6 / 2); clk_peri 125 MHz from PLL_USB
// (12 MHz * 125 / 6 / 2), so that SPI0 runs at clk_peri / 2 = 62.5 MHz, the ST7789's
// fastest write clock. USB, the ADC and the RTC, which also hang on PLL_USB, are not used;
// their clocks are stopped.
inline constexpr uint32_t kSysHz = 133000000;
inline constexpr uint32_t kPeriHz = 125000000;
inline constexpr uint32_t kSpiHz = 62500000;

}  // namespace fixel_pico::board
