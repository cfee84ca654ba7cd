// RISC-V instruction counting with the instret counter (the Zicntr CSRs instret/instreth,
// read in machine mode). Under QEMU's `-icount shift=0` it is QEMU's instruction count
// itself: one per executed instruction, so one tick is one instruction (on hardware it counts
// retired instructions too). The same interface as boards/mps2/icount.hpp (SysTick), so that
// the benchmark and the counter check build for both; firmware/icount_check validates it
// against loops of known instruction count. Cross-only code.
#pragma once
#include <stdint.h>

namespace fw::riscv {

constexpr uint32_t kInstructionsPerTick = 1;

// Starts a measurement (remembers the 64-bit counter).
void counter_start();
// Instructions since counter_start(). Sets *wrapped when more than 2^32 - 1 have passed,
// which makes the 32-bit result meaningless.
uint32_t counter_ticks(bool* wrapped);

}  // namespace fw::riscv
