// mps2 board glue: instruction counting with SysTick. In QEMU's mps2-an385 /
// an386 models SysTick on the processor clock runs at 25 MHz; with
// `-icount shift=0` virtual time advances 1 ns per instruction, so one SysTick
// tick is exactly 40 instructions. (Semihosting SYS_CLOCK/SYS_ELAPSED report
// host time and are useless here.) firmware/icount_check validates the factor
// against loops of known instruction count. Cross-only code.
#pragma once
#include <stdint.h>

namespace fw::mps2 {

constexpr uint32_t kInstructionsPerTick = 40;  // 1e9 ns/s / 25e6 ticks/s

// SysTick as a free-running 24-bit down counter on the processor clock.
void counter_start();
// Ticks since counter_start(). Sets *wrapped when the counter passed zero
// (a span longer than 2^24 ticks = 671 M instructions), which makes the
// result meaningless.
uint32_t counter_ticks(bool* wrapped);

}  // namespace fw::mps2
