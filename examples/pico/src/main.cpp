// fixel on a Raspberry Pi Pico: a lit torus turned a step per frame (spin.hpp), rendered
// line by line by the fixel core straight into an ST7789 240x240 panel on SPI0, each line
// sent by DMA while the next renders. The panel's GRAM is the only frame buffer. The board
// side (clocks, UART0 report, SPI0 + DMA, the panel, the line buffers, the second core) is
// boards/pico. With FIXEL_PICO_CORES=2 (the default) core 0 renders the top half of each
// frame and core 1 the bottom half; with 1, core 0 renders it all.
#include "fixel/pico/st7789_display.hpp"
#include "spin.hpp"

int main() {
  static fixel::pico::St7789Display display;  // the wiring of boards/pico/README.md
  display.begin();
  static fixel::pico::CoresRenderer<32 * 1024> renderer(spin::limits());  // per core; the torus needs 15,520 B
  static spin::Frame frame;
  for (uint32_t k = 0;; ++k) display.render(renderer, frame.turn(spin::S::kScene, spin::turn(k)), spin::target());
}
