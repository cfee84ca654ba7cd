// Clocks and UART stdio of fixel_pico: clk_sys 133 MHz from PLL_SYS, clk_peri 125 MHz from
// PLL_USB (pins.hpp says why), then the SDK's stdio on UART0 (GP0, 115200), whose baud rate
// follows clk_peri, so this comes first.
#pragma once

namespace fixel::pico {

void setup_clocks_and_uart();

// Prints "FIXEL PICO halt: <why>" and stops (the emulator harness fails on that line).
[[noreturn]] void halt(const char* why);

}  // namespace fixel::pico
