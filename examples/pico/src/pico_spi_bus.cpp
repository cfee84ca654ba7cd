#include "pico_spi_bus.hpp"

#include <string.h>

#include "board.hpp"
#include "hardware/dma.h"
#include "hardware/gpio.h"
#include "hardware/spi.h"
#include "pico/time.h"

namespace fixel_pico {

using fixel::display::Dc;
using fixel::display::Rate;

namespace {
void output_pin(unsigned pin, bool level) {
  gpio_init(pin);
  gpio_put(pin, level);
  gpio_set_dir(pin, GPIO_OUT);
}
}  // namespace

uint32_t PicoSpiBus::begin(uint32_t spi_hz) {
  const uint32_t actual = spi_init(spi0, spi_hz);
  // Mode 3 works with and without a CS pin on the module (CS is held low here).
  spi_set_format(spi0, 8, SPI_CPOL_1, SPI_CPHA_1, SPI_MSB_FIRST);
  gpio_set_function(board::kSpiSck, GPIO_FUNC_SPI);
  gpio_set_function(board::kSpiTx, GPIO_FUNC_SPI);
  output_pin(board::kCs, false);
  output_pin(board::kDc, false);
  output_pin(board::kReset, true);
  output_pin(board::kBacklight, false);
  dc_data_ = false;

  channel_ = dma_claim_unused_channel(true);
  dma_channel_config c = dma_channel_get_default_config(static_cast<uint>(channel_));
  channel_config_set_transfer_data_size(&c, DMA_SIZE_8);
  channel_config_set_read_increment(&c, true);
  channel_config_set_write_increment(&c, false);
  channel_config_set_dreq(&c, spi_get_dreq(spi0, true));
  dma_channel_configure(static_cast<uint>(channel_), &c, &spi_get_hw(spi0)->dr, buffers_[0], 0, false);
  return actual;
}

void PicoSpiBus::wait_idle() {
  dma_channel_wait_for_finish_blocking(static_cast<uint>(channel_));
  while (spi_is_busy(spi0)) {
  }
  // DMA sends without reading: drop what the receiver collected and its overrun flag.
  while (spi_is_readable(spi0)) (void)spi_get_hw(spi0)->dr;
  spi_get_hw(spi0)->icr = SPI_SSPICR_RORIC_BITS;
}

void PicoSpiBus::set_dc(Dc dc) {
  dc_data_ = dc == Dc::data;
  gpio_put(board::kDc, dc_data_);
}

void PicoSpiBus::send_dma(const uint8_t* bytes, size_t n) {
  dma_channel_transfer_from_buffer_now(static_cast<uint>(channel_), bytes, static_cast<uint32_t>(n));
}

void PicoSpiBus::write(Dc dc, Rate rate, const uint8_t* bytes, size_t n) {
  if (rate != Rate::pixel || dc != Dc::data) {
    // D/C changes only when the shifter is empty; a few bytes, blocking.
    wait_idle();
    set_dc(dc);
    spi_write_blocking(spi0, bytes, n);
    return;
  }
  while (n > 0) {
    const size_t k = n < kBufferBytes ? n : kBufferBytes;
    uint8_t* buf = buffers_[next_];
    memcpy(buf, bytes, k);  // meanwhile the other buffer may still be on the wire
    if (dc_data_) {
      dma_channel_wait_for_finish_blocking(static_cast<uint>(channel_));
    } else {
      wait_idle();
      set_dc(Dc::data);
    }
    send_dma(buf, k);
    next_ ^= 1u;
    bytes += k;
    n -= k;
  }
}

void PicoSpiBus::set_reset(bool asserted) { gpio_put(board::kReset, !asserted); }

void PicoSpiBus::set_backlight(bool on) { gpio_put(board::kBacklight, on); }

void PicoSpiBus::delay_us(uint32_t us) { sleep_us(us); }

void PicoSpiBus::flush() { wait_idle(); }

}  // namespace fixel_pico
