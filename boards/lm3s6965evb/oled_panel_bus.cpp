// See oled_panel_bus.hpp.
#include "lm3s6965evb/oled_panel_bus.hpp"

namespace fw::lm3s {

void OledPanelBus::delay_us(uint32_t us) {
  // About 4 cycles per iteration at 50 MHz.
  for (volatile uint32_t i = 0; i < us * 12u; ++i) {
  }
}

}  // namespace fw::lm3s
