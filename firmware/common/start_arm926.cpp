// C++ side of startup_arm926.S: stack paint, then the common runtime start,
// and the trap reporter the exception vectors branch to.
#include <stdint.h>

#include "runtime.hpp"
#include "semihost.hpp"

extern "C" [[noreturn]] void fw_arm926_c_start() {
  fw::paint_stack();
  fw_start();
}

// kind: 1 undefined, 2 SWI, 3 prefetch abort, 4 data abort, 5 other.
// lr is the banked link register (faulting address + 4 or + 8).
extern "C" [[noreturn]] void fw_arm926_trap(uint32_t kind, uint32_t lr) {
  namespace sh = fw::semihost;
  sh::write("FIXEL HARDFAULT arm926 trap=");
  sh::write_dec(kind);
  sh::write(" lr=0x");
  sh::write_hex(lr, 8);
  if (fw::stack_overflowed()) sh::write(" stack_overflow=1 (the stack ran into .bss)");
  sh::write("\n");
  sh::exit(3);
}
