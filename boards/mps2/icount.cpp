// See icount.hpp. SysTick registers: ARMv7-M ARM B3.3 (also on ARMv6-M).
#include "icount.hpp"

namespace fw::mps2 {
namespace {
inline volatile uint32_t& reg(uint32_t a) { return *reinterpret_cast<volatile uint32_t*>(a); }
constexpr uint32_t kCsr = 0xE000E010, kRvr = 0xE000E014, kCvr = 0xE000E018;
constexpr uint32_t kCsrEnable = 1u << 0, kCsrClkSource = 1u << 2, kCsrCountFlag = 1u << 16;
constexpr uint32_t kMax = 0x00FFFFFFu;
uint32_t g_start;
}  // namespace

void counter_start() {
  reg(kCsr) = 0;
  reg(kRvr) = kMax;
  reg(kCvr) = 0;  // any write clears the count and COUNTFLAG
  reg(kCsr) = kCsrEnable | kCsrClkSource;
  const uint32_t clear = reg(kCsr);  // reading clears COUNTFLAG set by the reload
  (void)clear;
  g_start = reg(kCvr);
}

uint32_t counter_ticks(bool* wrapped) {
  const uint32_t now = reg(kCvr);
  *wrapped = (reg(kCsr) & kCsrCountFlag) != 0;
  return (g_start - now) & kMax;
}

}  // namespace fw::mps2
