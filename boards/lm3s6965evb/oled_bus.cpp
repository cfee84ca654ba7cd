// See oled_bus.hpp. Register offsets from the LM3S6965 datasheet (SSI and GPIO
// chapters); the PL022/PL061 layouts are ARM's.
#include "oled_bus.hpp"

namespace fw::lm3s {
namespace {
inline volatile uint32_t& reg(uint32_t a) { return *reinterpret_cast<volatile uint32_t*>(a); }

constexpr uint32_t kSysctlRcgc1 = 0x400FE104;  // bit 4: SSI0
constexpr uint32_t kSysctlRcgc2 = 0x400FE108;  // bit 2: GPIO port C
constexpr uint32_t kGpioC = 0x40006000;
constexpr uint32_t kGpioDir = 0x400, kGpioDen = 0x51C;
constexpr uint32_t kPinDc = 1u << 7;
constexpr uint32_t kSsi0 = 0x40008000;
constexpr uint32_t kSsiCr0 = 0x00, kSsiCr1 = 0x04, kSsiDr = 0x08, kSsiSr = 0x0C, kSsiCpsr = 0x10;
constexpr uint32_t kSrTnf = 1u << 1, kSrRne = 1u << 2, kSrBsy = 1u << 4;

bool g_dc_data = false;

void drain() {
  const uint32_t discard = reg(kSsi0 + kSsiDr);
  (void)discard;
}

void wait_idle() {
  while (reg(kSsi0 + kSsiSr) & kSrBsy) {
  }
  while (reg(kSsi0 + kSsiSr) & kSrRne) drain();
}

void set_dc(bool data) {
  // PL061 masked write: address bits [9:2] select the pins written.
  reg(kGpioC + (kPinDc << 2)) = data ? kPinDc : 0u;
  g_dc_data = data;
}
}  // namespace

void oled_bus_init() {
  reg(kSysctlRcgc1) |= 1u << 4;
  reg(kSysctlRcgc2) |= 1u << 2;
  reg(kGpioC + kGpioDir) |= kPinDc;
  reg(kGpioC + kGpioDen) |= kPinDc;
  set_dc(false);
  reg(kSsi0 + kSsiCr1) = 0;     // disabled while configuring, master
  reg(kSsi0 + kSsiCpsr) = 2;    // prescaler: fastest even divisor
  reg(kSsi0 + kSsiCr0) = 0x07;  // SCR 0, SPH 0, SPO 0, Freescale SPI, 8-bit
  reg(kSsi0 + kSsiCr1) = 0x02;  // SSE
  wait_idle();
}

void oled_write(bool data, const uint8_t* bytes, size_t n) {
  if (data != g_dc_data) {
    wait_idle();
    set_dc(data);
  }
  for (size_t i = 0; i < n; ++i) {
    while ((reg(kSsi0 + kSsiSr) & kSrTnf) == 0) {
    }
    reg(kSsi0 + kSsiDr) = bytes[i];
    // One byte out, one byte in: keep the receive FIFO from filling up.
    while ((reg(kSsi0 + kSsiSr) & kSrRne) == 0) {
    }
    drain();
  }
}

}  // namespace fw::lm3s
