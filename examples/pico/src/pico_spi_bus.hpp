// A fixel::display::Bus on the RP2040's SPI0 + GPIO: what lets the core's own ST7789 driver
// (fixel/display/dcs_panel.hpp) run on a Pico.
//
// Pixel writes go out by DMA from two line buffers in turn: write() copies the line into
// the buffer that is not being sent, waits for the previous transfer, starts this one and
// returns, so the renderer computes line N + 1 while line N is on the wire. The copy is
// needed because the renderer reuses its band buffer for the next line as soon as
// write_lines() returns. Commands and parameters are short: they wait for the link to be
// idle (D/C may only change between bytes), then go out with blocking SPI writes.
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "fixel/display/bus.hpp"

namespace fixel_pico {

class PicoSpiBus final : public fixel::display::Bus {
 public:
  // One RGB565 line of the 240-pixel panel per buffer; longer writes go in chunks.
  static constexpr size_t kBufferBytes = 240 * 2;

  // Sets up SPI0 (mode 3, 8 bit, `spi_hz`), its pins, D/C, reset, backlight, CS and a DMA
  // channel. Returns the SPI clock the divider gave.
  uint32_t begin(uint32_t spi_hz);

  void write(fixel::display::Dc dc, fixel::display::Rate rate, const uint8_t* bytes, size_t n) override;
  void set_reset(bool asserted) override;
  void set_backlight(bool on) override;
  void delay_us(uint32_t us) override;
  // Waits until the last DMA transfer has left the SPI shifter.
  void flush() override;

 private:
  void wait_idle();
  void set_dc(fixel::display::Dc dc);
  void send_dma(const uint8_t* bytes, size_t n);

  alignas(4) uint8_t buffers_[2][kBufferBytes] = {};
  unsigned next_ = 0;     // the buffer the next pixel write fills
  int channel_ = -1;      // DMA channel
  bool dc_data_ = false;  // current D/C level
};

}  // namespace fixel_pico
