// A fixel::display::Bus on the RP2040's SPI0 + GPIO: what lets the core's own ST7789 driver
// (fixel/display/dcs_panel.hpp) run on a Pico.
//
// Asynchronous pixel writes (Bus::start_write): each goes into a short queue and out by DMA
// straight from the caller's bytes (the panel's line buffers, which the renderer fills: no
// copy); the DMA completion interrupt reports the write done (Bus::write_done) and starts
// the next queued one, so the renderer computes line N + 1 while line N is on the wire.
// Blocking writes (Bus::write: commands, parameters, and pixels when the panel has no line
// buffers) wait for the queue and the link to be idle (D/C may only change between bytes),
// then go out and are waited for. The wait pin (pins.hpp) is high while the CPU waits here,
// so the emulator test can count the cycles spent waiting. One bus per program (it owns
// SPI0 and DMA_IRQ_0).
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "fixel/display/bus.hpp"
#include "fixel/pico/pins.hpp"

namespace fixel::pico {

class SpiBus final : public fixel::display::Bus {
 public:
  // Started writes the DMA queue holds (in flight + waiting); the panel has at most as many
  // in flight as it has line buffers, so a start_write rarely waits for room.
  static constexpr unsigned kQueue = 4;

  // Sets up SPI0 (mode 3, 8 bit, `spi_hz`), its pins, D/C, reset, backlight, CS, the wait
  // pin, a DMA channel and its completion interrupt (DMA_IRQ_0). Returns the SPI clock the
  // divider gave. Call once.
  uint32_t begin(const Pins& pins, uint32_t spi_hz);

  void write(fixel::display::Dc dc, fixel::display::Rate rate, const uint8_t* bytes, size_t n) override;
  void set_reset(bool asserted) override;
  void set_backlight(bool on) override;
  void delay_us(uint32_t us) override;
  // Waits until every started write has left the SPI shifter.
  void flush() override;
  // Waits (wait pin high) for the completion interrupt to report `ticket`.
  void wait(uint32_t ticket) override;

  // Called by the DMA_IRQ_0 handler: the running transfer is done, the next one starts.
  void on_dma_done();

 protected:
  void begin_write(fixel::display::Dc dc, fixel::display::Rate rate, const uint8_t* bytes, size_t n) override;

 private:
  struct Pending {
    const uint8_t* bytes;
    uint32_t n;
  };
  void wait_idle();
  void set_dc(fixel::display::Dc dc);
  void start_head();

  Pending queue_[kQueue] = {};
  volatile unsigned head_ = 0;   // the transfer running (or next to run); the IRQ advances it
  volatile unsigned count_ = 0;  // queued writes, the running one included
  int channel_ = -1;             // DMA channel
  Pins pins_{};
  uint32_t wait_mask_ = 0;  // the wait pin's bit in the SIO set/clear registers
  bool dc_data_ = false;         // current D/C level
};

}  // namespace fixel::pico
