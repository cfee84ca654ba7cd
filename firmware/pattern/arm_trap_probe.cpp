// versatilepb: executes an undefined instruction in ARM state. The exception
// table startup_arm926.S installed at address 0 must report it over
// semihosting and exit with status 3.
#include "semihost.hpp"

int main() {
  fw::semihost::write("FIXEL about to fault\n");
  __asm__ volatile(".word 0xe7f000f0");  // permanently undefined (UDF) in ARM state
  return 0;
}
