// Runs loops whose instruction count is known exactly from their code and
// prints what the board's counter (fw::icount: SysTick on mps2, instret on
// RISC-V) measured for each:
//   "FIXEL ICOUNT n=<iterations> expected=<instructions> ticks=<t> wrapped=<0|1>"
// The loop (loop.S) is hand-written Thumb-1, valid on M0, M3 and M4:
//   1: subs r0, #1 ; bne 1b      -> 2 instructions per iteration
// (loop_riscv.S: addi a0, a0, -1 ; bnez a0, 1b, the same 2 on RISC-V)
// plus a fixed overhead measured with n = 0 style calibration (the host test
// fits ticks against n and checks the slope is 2 instructions / 40 = 1/20
// tick per iteration on mps2 and the intercept is small). QEMU counts instructions,
// not cycles, so the expected value does not depend on the core.
#include "instruction_counter.hpp"
#include "semihost.hpp"

extern "C" void fw_icount_loop(uint32_t n);  // loop.S

namespace {

// Returns the ticks for n iterations of the 2-instruction loop. n >= 1.
uint32_t measure(uint32_t n, bool* wrapped) {
  fw::icount::counter_start();
  fw_icount_loop(n);
  return fw::icount::counter_ticks(wrapped);
}

}  // namespace

int main() {
  namespace sh = fw::semihost;
  static const uint32_t kN[] = {1000, 10000, 100000, 1000000, 4000000};
  for (uint32_t n : kN) {
    bool wrapped = false;
    const uint32_t ticks = measure(n, &wrapped);
    sh::write("FIXEL ICOUNT n=");
    sh::write_dec(n);
    sh::write(" expected=");
    sh::write_dec(2 * n);
    sh::write(" ticks=");
    sh::write_dec(ticks);
    sh::write(" wrapped=");
    sh::write_dec(wrapped ? 1u : 0u);
    sh::write("\n");
  }
  return 0;
}
