// See instret.hpp. RV32 reads the 64-bit counter as two halves; the high half is read again
// to catch a carry between the two reads.
#include "instret.hpp"

namespace fw::riscv {
namespace {
uint64_t g_start;

uint64_t instret64() {
  uint32_t hi, lo, hi2;
  do {
    __asm__ volatile("csrr %0, instreth" : "=r"(hi));
    __asm__ volatile("csrr %0, instret" : "=r"(lo));
    __asm__ volatile("csrr %0, instreth" : "=r"(hi2));
  } while (hi != hi2);
  return (static_cast<uint64_t>(hi) << 32) | lo;
}
}  // namespace

void counter_start() { g_start = instret64(); }

uint32_t counter_ticks(bool* wrapped) {
  const uint64_t n = instret64() - g_start;
  *wrapped = (n >> 32) != 0;
  return static_cast<uint32_t>(n);
}

}  // namespace fw::riscv
