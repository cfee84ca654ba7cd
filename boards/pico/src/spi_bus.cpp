#include "fixel/pico/spi_bus.hpp"

#include <hardware/dma.h>
#include <hardware/gpio.h>
#include <hardware/irq.h>
#include <hardware/spi.h>
#include <hardware/sync.h>
#include <pico/time.h>

namespace fixel::pico {

using fixel::display::Dc;
using fixel::display::Rate;

namespace {
SpiBus* g_bus = nullptr;  // the one bus the DMA interrupt reports to

void dma_irq0() { g_bus->on_dma_done(); }

void output_pin(unsigned pin, bool level) {
  gpio_init(pin);
  gpio_put(pin, level);
  gpio_set_dir(pin, GPIO_OUT);
}

// The wait pin is high while the CPU waits for the link (pins.hpp).
struct Waiting {
  explicit Waiting(uint32_t mask) : mask_(mask) { gpio_set_mask(mask_); }
  ~Waiting() { gpio_clr_mask(mask_); }
  uint32_t mask_;
};
}  // namespace

uint32_t SpiBus::begin(const Pins& pins, uint32_t spi_hz) {
  pins_ = pins;
  wait_mask_ = 1u << pins.wait;
  const uint32_t actual = spi_init(spi0, spi_hz);
  // Mode 3 works with and without a CS pin on the module (CS is held low here).
  spi_set_format(spi0, 8, SPI_CPOL_1, SPI_CPHA_1, SPI_MSB_FIRST);
  gpio_set_function(pins.sck, GPIO_FUNC_SPI);
  gpio_set_function(pins.tx, GPIO_FUNC_SPI);
  output_pin(pins.cs, false);
  output_pin(pins.dc, false);
  output_pin(pins.reset, true);
  output_pin(pins.backlight, false);
  output_pin(pins.wait, false);
  dc_data_ = false;

  channel_ = dma_claim_unused_channel(true);
  const uint ch = static_cast<uint>(channel_);
  dma_channel_config c = dma_channel_get_default_config(ch);
  channel_config_set_transfer_data_size(&c, DMA_SIZE_8);
  channel_config_set_read_increment(&c, true);
  channel_config_set_write_increment(&c, false);
  channel_config_set_dreq(&c, spi_get_dreq(spi0, true));
  dma_channel_configure(ch, &c, &spi_get_hw(spi0)->dr, nullptr, 0, false);
  g_bus = this;
  dma_channel_acknowledge_irq0(ch);
  dma_channel_set_irq0_enabled(ch, true);
  irq_set_exclusive_handler(DMA_IRQ_0, dma_irq0);
  irq_set_enabled(DMA_IRQ_0, true);
  return actual;
}

void SpiBus::start_head() {
  const Pending& p = queue_[head_];
  dma_channel_transfer_from_buffer_now(static_cast<uint>(channel_), p.bytes, p.n);
}

void SpiBus::on_dma_done() {
  dma_channel_acknowledge_irq0(static_cast<uint>(channel_));
  if (count_ == 0) return;
  write_done();  // the DMA has read the last byte: the buffer is the caller's again
  head_ = (head_ + 1u) % kQueue;
  count_ = count_ - 1u;
  if (count_ != 0) start_head();
}

void SpiBus::begin_write(Dc dc, Rate rate, const uint8_t* bytes, size_t n) {
  if (rate != Rate::pixel || dc != Dc::data || n == 0) {
    Bus::begin_write(dc, rate, bytes, n);  // blocking, then complete
    return;
  }
  if (!dc_data_) {
    wait_idle();
    set_dc(Dc::data);
  }
  if (count_ == kQueue) {
    Waiting w(wait_mask_);
    while (count_ == kQueue) tight_loop_contents();
  }
  const uint32_t irq = save_and_disable_interrupts();
  queue_[(head_ + count_) % kQueue] = Pending{bytes, static_cast<uint32_t>(n)};
  count_ = count_ + 1u;
  if (count_ == 1u) start_head();  // the DMA was idle
  restore_interrupts(irq);
}

void SpiBus::wait(uint32_t ticket) {
  if (done(ticket)) return;
  Waiting w(wait_mask_);
  while (!done(ticket)) tight_loop_contents();
}

void SpiBus::wait_idle() {
  Waiting w(wait_mask_);
  while (count_ != 0) tight_loop_contents();
  dma_channel_wait_for_finish_blocking(static_cast<uint>(channel_));
  while (spi_is_busy(spi0)) {
  }
  // DMA sends without reading: drop what the receiver collected and its overrun flag.
  while (spi_is_readable(spi0)) (void)spi_get_hw(spi0)->dr;
  spi_get_hw(spi0)->icr = SPI_SSPICR_RORIC_BITS;
}

void SpiBus::set_dc(Dc dc) {
  dc_data_ = dc == Dc::data;
  gpio_put(pins_.dc, dc_data_);
}

void SpiBus::write(Dc dc, Rate rate, const uint8_t* bytes, size_t n) {
  if (n == 0) return;
  if (rate == Rate::pixel && dc == Dc::data) {
    wait(start_write(dc, rate, bytes, n));  // by DMA, from the caller's bytes, waited for
    return;
  }
  // D/C changes only when the shifter is empty; a few bytes, blocking.
  wait_idle();
  set_dc(dc);
  spi_write_blocking(spi0, bytes, n);
}

void SpiBus::set_reset(bool asserted) { gpio_put(pins_.reset, !asserted); }

void SpiBus::set_backlight(bool on) { gpio_put(pins_.backlight, on); }

void SpiBus::delay_us(uint32_t us) { sleep_us(us); }

void SpiBus::flush() { wait_idle(); }

}  // namespace fixel::pico
