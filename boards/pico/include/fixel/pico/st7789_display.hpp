// fixel::pico::St7789Display: everything between the renderer and a DCS panel (the ST7789
// 240x240 by default) on a Pico's SPI0, so that a program only builds its scene:
//   - begin(): the clocks and UART stdio (clocks.hpp), SpiBus (SPI0 + one DMA channel, D/C,
//     reset, backlight, CS), the panel's reset and init sequence (the core's DcsPanel), and
//     the line buffers the renderer fills and the DMA sends (a LineBufferRing given to the
//     panel); it prints the pins, clocks and output mode over UART0 and halts on failure.
//   - render(): one frame into the panel, the frame pin high meanwhile, and the frame's
//     stats printed over UART0 ("FIXEL PICO frame=k ok= covered= ..."; tests/rp2040 reads
//     the pins line and these).
// One display per program (the bus owns SPI0 and DMA_IRQ_0). Keep it in static storage:
// the line buffers are in the object.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "fixel/display/dcs_panel.hpp"
#include "fixel/line_buffers.hpp"
#include "fixel/pico/dual_core.hpp"
#include "fixel/pico/pins.hpp"
#include "fixel/pico/spi_bus.hpp"
#include "fixel/renderer.hpp"

#include <hardware/gpio.h>

// Line buffers (2..8; 0 = blocking output: every line sent from the renderer's own buffer
// and waited for) and the bytes of each (a panel line at its format). fixel_pico.cmake sets
// both from its cache variables.
#ifndef FIXEL_PICO_LINE_BUFFERS
#define FIXEL_PICO_LINE_BUFFERS 2
#endif
#ifndef FIXEL_PICO_LINE_BYTES
#define FIXEL_PICO_LINE_BYTES 480
#endif
// Cores that render each frame: 1, or 2 (DualCore). fixel_pico_cores() sets it.
#ifndef FIXEL_PICO_CORES
#define FIXEL_PICO_CORES 1
#endif

namespace fixel::pico {

class St7789Display {
 public:
  static constexpr unsigned kLineBuffers = FIXEL_PICO_LINE_BUFFERS;
  static constexpr size_t kLineBytes = FIXEL_PICO_LINE_BYTES;
  static_assert(kLineBuffers == 0 || (kLineBuffers >= 2 && kLineBuffers <= LineBufferRing::kMaxBuffers),
                "FIXEL_PICO_LINE_BUFFERS: 0 (blocking) or 2..8");

  explicit St7789Display(const Pins& pins = Pins{}, const display::DcsPanelDesc& panel = display::kSt7789_240x240,
                         uint8_t rotation = 0, uint32_t spi_hz = kSpiHz) noexcept;

  void begin();
  // Renders the frame into the panel; false if the renderer failed (the stats line says so).
  bool render(Renderer& renderer, const Scene& scene, const RenderTarget& target);
  // The same on both cores (dual_core.hpp; built with FIXEL_PICO_CORES=2).
  bool render(DualCore& renderer, const Scene& scene, const RenderTarget& target);

  display::DcsPanel& panel() { return panel_; }
  SpiBus& bus() { return bus_; }

 private:
  Pins pins_;
  uint32_t spi_hz_;
  SpiBus bus_;
  display::DcsPanel panel_;
  alignas(4) uint8_t lines_[kLineBuffers > 0 ? kLineBuffers : 1][kLineBytes] = {};
  LineBufferRing ring_{ring_over(lines_)};
  static LineBufferRing ring_over(uint8_t (&lines)[kLineBuffers > 0 ? kLineBuffers : 1][kLineBytes]) noexcept {
    uint8_t* p[kLineBuffers > 0 ? kLineBuffers : 1];
    for (unsigned i = 0; i < sizeof p / sizeof p[0]; ++i) p[i] = lines[i];
    return LineBufferRing(p, static_cast<uint8_t>(kLineBuffers), kLineBytes);
  }
  uint32_t frame_ = 0;

  // One frame with the frame pin high, then its report.
  template <class R>
  bool timed_frame(R& renderer, const Scene& scene, const RenderTarget& target) {
    RenderStats stats;
    gpio_put(pins_.frame, true);
    const bool ok = renderer.render(scene, target, panel_, &stats);
    gpio_put(pins_.frame, false);  // end_frame() has flushed: the last pixel has left
    report(ok, stats);
    return ok;
  }
  void report(bool ok, const RenderStats& stats);
};

// A renderer with its arena in the object (static storage: `static ArenaRenderer<N> r(l)`).
// Prints "FIXEL PICO arena need=.. have=.." and halts when the arena is too small.
void report_arena(const RendererLimits& limits, size_t have, bool ok);
template <size_t kArenaBytes>
struct ArenaStorage {
  alignas(8) uint8_t arena[kArenaBytes];
};
template <size_t kArenaBytes>
class ArenaRenderer : private ArenaStorage<kArenaBytes>, public Renderer {
 public:
  explicit ArenaRenderer(const RendererLimits& limits) noexcept
      : Renderer(limits, ArenaStorage<kArenaBytes>::arena, kArenaBytes) {
    report_arena(limits, kArenaBytes, ok());
  }
};

// The renderer of FIXEL_PICO_CORES (fixel_pico.cmake): ArenaRenderer<N> on one core, or
// DualCoreRenderer<N> (an arena of N bytes on each core).
#if FIXEL_PICO_CORES == 2
template <size_t kArenaBytes>
using CoresRenderer = DualCoreRenderer<kArenaBytes>;
#else
template <size_t kArenaBytes>
using CoresRenderer = ArenaRenderer<kArenaBytes>;
#endif

}  // namespace fixel::pico
