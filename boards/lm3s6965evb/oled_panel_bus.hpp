// lm3s6965evb board glue: fixel's display Bus (fixel/display/bus.hpp) on top of
// the OLED's SSI0 + GPIO C7 link (oled_bus.hpp), so that the portable SSD0323
// panel driver (fixel/display/ssd0323.hpp) drives the board's real, emulated
// OLED. The board has no OLED reset line under software control and no
// backlight; delays are busy loops at the 50 MHz core clock (approximate:
// QEMU's SSD0323 model does not check timing).
#pragma once
#include "fixel/display/bus.hpp"
#include "lm3s6965evb/oled_bus.hpp"

namespace fw::lm3s {

class OledPanelBus final : public fixel::display::Bus {
 public:
  OledPanelBus() { oled_bus_init(); }
  void write(fixel::display::Dc dc, fixel::display::Rate, const uint8_t* bytes, size_t n) override {
    oled_write(dc == fixel::display::Dc::data, bytes, n);
  }
  void set_reset(bool) override {}
  void delay_us(uint32_t us) override;
};

}  // namespace fw::lm3s
