#include "fixel/pico/st7789_display.hpp"

#include <stdio.h>

#include "fixel/pico/clocks.hpp"

#include <hardware/clocks.h>
#include <hardware/gpio.h>

namespace fixel::pico {

St7789Display::St7789Display(const Pins& pins, const display::DcsPanelDesc& panel, uint8_t rotation,
                             uint32_t spi_hz) noexcept
    : pins_(pins), spi_hz_(spi_hz), panel_(bus_, panel, rotation) {}

void St7789Display::begin() {
  setup_clocks_and_uart();
  gpio_init(pins_.frame);
  gpio_set_dir(pins_.frame, GPIO_OUT);
  printf("FIXEL PICO pins sck=%u tx=%u cs=%u dc=%u reset=%u backlight=%u frame=%u wait=%u\n", pins_.sck, pins_.tx,
         pins_.cs, pins_.dc, pins_.reset, pins_.backlight, pins_.frame, pins_.wait);
  const uint32_t spi_hz = bus_.begin(pins_, spi_hz_);
  printf("FIXEL PICO clocks sys=%lu peri=%lu spi=%lu\n", static_cast<unsigned long>(clock_get_hz(clk_sys)),
         static_cast<unsigned long>(clock_get_hz(clk_peri)), static_cast<unsigned long>(spi_hz));
  if (panel_.init() != display::BusStatus::ok) halt("panel init");
  if (kLineBuffers > 0 && line_bytes(panel_.format(), panel_.width()) > kLineBytes)
    halt("a panel line is larger than FIXEL_PICO_LINE_BYTES");
  panel_.use_line_buffers(&ring_);  // ignored (blocking output) with fewer than two buffers
  printf("FIXEL PICO output=%s line_buffers=%u\n", kLineBuffers >= 2 ? "dma" : "blocking", kLineBuffers);
}

bool St7789Display::render(Renderer& renderer, const Scene& scene, const RenderTarget& target) {
  return timed_frame(renderer, scene, target);
}

void St7789Display::report(bool ok, const RenderStats& stats) {
  printf("FIXEL PICO frame=%lu ok=%d covered=%lu shaded=%lu drawn=%lu dropped=%lu active_peak=%lu\n",
         static_cast<unsigned long>(frame_++), ok ? 1 : 0, static_cast<unsigned long>(stats.pixels_covered),
         static_cast<unsigned long>(stats.pixels_shaded), static_cast<unsigned long>(stats.triangles_drawn),
         static_cast<unsigned long>(stats.capacity_dropped), static_cast<unsigned long>(stats.active_peak));
  if (!ok) {
    char why[96];
    describe_failure(stats, why, sizeof why);
    printf("FIXEL PICO frame failed: %s\n", why);
  }
}

void report_arena(const RendererLimits& limits, size_t have, bool ok) {
  printf("FIXEL PICO arena need=%lu have=%lu\n", static_cast<unsigned long>(Renderer::arena_bytes(limits)),
         static_cast<unsigned long>(have));
  if (!ok) halt("arena too small");
}

}  // namespace fixel::pico
