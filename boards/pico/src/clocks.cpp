#include "fixel/pico/clocks.hpp"

#include <stdio.h>

#include "fixel/pico/pins.hpp"

#include <hardware/clocks.h>
#include <hardware/pll.h>
#include <pico/stdlib.h>

namespace fixel::pico {

// VCO = output x both post dividers: 1596 MHz and 1500 MHz, inside the PLL's 750..1600 MHz.
void setup_clocks_and_uart() {
  constexpr uint kPostDiv1 = 6, kPostDiv2 = 2;
  set_sys_clock_pll(kSysHz * kPostDiv1 * kPostDiv2, kPostDiv1, kPostDiv2);
  clock_stop(clk_usb);
  clock_stop(clk_adc);
  clock_stop(clk_rtc);
  pll_init(pll_usb, 1, kPeriHz * kPostDiv1 * kPostDiv2, kPostDiv1, kPostDiv2);
  clock_configure(clk_peri, 0, CLOCKS_CLK_PERI_CTRL_AUXSRC_VALUE_CLKSRC_PLL_USB, kPeriHz, kPeriHz);
  stdio_init_all();
}

void halt(const char* why) {
  printf("FIXEL PICO halt: %s\n", why);
  for (;;) tight_loop_contents();
}

}  // namespace fixel::pico
