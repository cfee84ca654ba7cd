// fixel on a Raspberry Pi Pico: a lit torus turned a step per frame (spin.hpp), rendered
// line by line by the fixel core straight into an ST7789 240x240 panel on SPI0, each line
// sent by DMA while the next renders. The panel's GRAM is the only frame buffer. The board
// side (clocks, UART0 report, SPI0 + DMA, the panel, the line buffers) is boards/pico.
#include "fixel/pico/st7789_display.hpp"
#include "spin.hpp"

int main() {
  static fixel::pico::St7789Display display;  // the wiring of boards/pico/README.md
  display.begin();
  static fixel::pico::ArenaRenderer<32 * 1024> renderer(spin::limits());  // the torus needs 15,520 B
  static spin::Frame frame;
  for (uint32_t k = 0;; ++k) display.render(renderer, frame.turn(spin::S::kScene, spin::turn(k)), spin::target());
}
