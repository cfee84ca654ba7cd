// RISC-V (RV32, machine mode) reset and trap code in C++, called from startup_riscv.S: the
// reset paints the stack and runs the shared runtime (runtime.cpp, fw_start); a trap reports
// "FIXEL HARDFAULT mcause=.. mepc=.. mtval=.." over semihosting and exits with status 3, the
// same status and prefix as the Cortex-M HardFault handler, so a crash fails its QEMU test at
// once instead of hanging it.
#include <stdint.h>

#include "runtime.hpp"
#include "semihost.hpp"

extern "C" [[noreturn]] void fw_riscv_reset() {
  fw::paint_stack();
  fw_start();
}

extern "C" [[noreturn]] void fw_riscv_trap_report(uint32_t mcause, uint32_t mepc, uint32_t mtval) {
  namespace sh = fw::semihost;
  sh::write("FIXEL HARDFAULT mcause=0x");
  sh::write_hex(mcause, 8);
  sh::write(" mepc=0x");
  sh::write_hex(mepc, 8);
  sh::write(" mtval=0x");
  sh::write_hex(mtval, 8);
  if (fw::stack_overflowed()) sh::write(" stack_overflow=1 (the stack ran into .bss)");
  sh::write("\n");
  sh::exit(3);
}
