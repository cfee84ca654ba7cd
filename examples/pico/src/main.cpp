// fixel on a Raspberry Pi Pico: a lit model, turned a step per frame (spin.hpp), rendered
// line by line by the fixel core straight into an ST7789 240x240 panel on SPI0. The
// core's own DCS panel driver is the renderer's line sink; the renderer renders each line
// straight into one of the line buffers below (LineBufferRing), and PicoSpiBus sends it by
// DMA while the next one is rendered. No frame buffer: the panel's GRAM is the only copy of
// the image. UART0 (GP0, 115200) reports the pins, the clocks and each frame.
#include <stdio.h>

#include "board.hpp"
#include "fixel/display/dcs_panel.hpp"
#include "fixel/line_buffers.hpp"
#include "fixel/renderer.hpp"
#include "hardware/clocks.h"
#include "hardware/gpio.h"
#include "hardware/pll.h"
#include "pico/stdlib.h"
#include "pico_spi_bus.hpp"
#include "spin.hpp"

namespace {

namespace board = fixel_pico::board;

// clk_sys from PLL_SYS, clk_peri from PLL_USB (board.hpp says why). VCO = output x both
// post dividers: 1596 MHz and 1500 MHz, inside the PLL's 750..1600 MHz.
void setup_clocks() {
  constexpr uint kPostDiv1 = 6, kPostDiv2 = 2;
  set_sys_clock_pll(board::kSysHz * kPostDiv1 * kPostDiv2, kPostDiv1, kPostDiv2);
  clock_stop(clk_usb);
  clock_stop(clk_adc);
  clock_stop(clk_rtc);
  pll_init(pll_usb, 1, board::kPeriHz * kPostDiv1 * kPostDiv2, kPostDiv1, kPostDiv2);
  clock_configure(clk_peri, 0, CLOCKS_CLK_PERI_CTRL_AUXSRC_VALUE_CLKSRC_PLL_USB, board::kPeriHz, board::kPeriHz);
}

alignas(8) uint8_t g_arena[32 * 1024];  // the baked torus needs 15,520 (printed at start-up)
fixel_pico::PicoSpiBus g_bus;

// Line buffers the renderer fills and the DMA sends from (CMake: FIXEL_PICO_LINE_BUFFERS;
// 0, FIXEL_PICO_OUTPUT=blocking, sends every line blocking from the renderer's own buffer).
#ifndef FIXEL_PICO_LINE_BUFFERS
#define FIXEL_PICO_LINE_BUFFERS 2
#endif
constexpr unsigned kLineBuffers = FIXEL_PICO_LINE_BUFFERS;
constexpr size_t kLineBytes = 240 * 2;  // one RGB565 line of the panel
alignas(4) uint8_t g_lines[kLineBuffers > 0 ? kLineBuffers : 1][kLineBytes];

[[noreturn]] void halt(const char* why) {
  printf("FIXEL PICO halt: %s\n", why);
  for (;;) tight_loop_contents();
}

}  // namespace

int main() {
  setup_clocks();
  stdio_init_all();
  gpio_init(board::kFramePin);
  gpio_set_dir(board::kFramePin, GPIO_OUT);
  printf("FIXEL PICO pins sck=%u tx=%u cs=%u dc=%u reset=%u backlight=%u frame=%u wait=%u\n", board::kSpiSck,
         board::kSpiTx, board::kCs, board::kDc, board::kReset, board::kBacklight, board::kFramePin,
         board::kWaitPin);
  const uint32_t spi_hz = g_bus.begin(board::kSpiHz);
  printf("FIXEL PICO clocks sys=%lu peri=%lu spi=%lu\n", static_cast<unsigned long>(clock_get_hz(clk_sys)),
         static_cast<unsigned long>(clock_get_hz(clk_peri)), static_cast<unsigned long>(spi_hz));

  fixel::display::DcsPanel panel(g_bus, fixel::display::kSt7789_240x240, 0);
  if (panel.init() != fixel::display::BusStatus::ok) halt("panel init");
  uint8_t* lines[kLineBuffers > 0 ? kLineBuffers : 1];
  for (unsigned i = 0; i < kLineBuffers; ++i) lines[i] = g_lines[i];
  static fixel::LineBufferRing ring(lines, static_cast<uint8_t>(kLineBuffers), kLineBytes);
  panel.use_line_buffers(&ring);  // ignored (blocking output) with fewer than two buffers
  printf("FIXEL PICO output=%s line_buffers=%u\n", kLineBuffers >= 2 ? "dma" : "blocking", kLineBuffers);

  const fixel::RendererLimits limits = fixel_pico::limits();
  printf("FIXEL PICO arena need=%lu have=%lu\n", static_cast<unsigned long>(fixel::Renderer::arena_bytes(limits)),
         static_cast<unsigned long>(sizeof g_arena));
  fixel::Renderer renderer(limits, g_arena, sizeof g_arena);
  if (!renderer.ok()) halt("arena too small");

  static fixel_pico::SpinFrame frame;
  for (uint32_t k = 0;; ++k) {
    fixel_pico::make_frame(k, frame);
    fixel::RenderStats stats;
    gpio_put(board::kFramePin, true);
    const bool ok = renderer.render(frame.scene, fixel_pico::target(), panel, &stats);
    gpio_put(board::kFramePin, false);  // end_frame() has flushed: the last pixel has left
    printf("FIXEL PICO frame=%lu ok=%d covered=%lu shaded=%lu drawn=%lu dropped=%lu active_peak=%lu\n",
           static_cast<unsigned long>(k), ok ? 1 : 0, static_cast<unsigned long>(stats.pixels_covered),
           static_cast<unsigned long>(stats.pixels_shaded), static_cast<unsigned long>(stats.triangles_drawn),
           static_cast<unsigned long>(stats.capacity_dropped), static_cast<unsigned long>(stats.active_peak));
  }
}
