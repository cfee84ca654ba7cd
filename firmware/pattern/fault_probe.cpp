// micro:bit: executes an undefined instruction on purpose. The HardFault
// handler must report it over semihosting and exit with status 3, so that a
// crashing firmware fails its test at once instead of hanging it.
#include "semihost.hpp"

int main() {
  fw::semihost::write("FIXEL about to fault\n");
  __builtin_trap();
}
