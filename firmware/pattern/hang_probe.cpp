// micro:bit: never exits (sleeps in WFI with no interrupt enabled). The
// harness self-test uses it to prove that a hung guest is stopped at the
// test's deadline and that its QEMU process is gone afterwards.
#include "semihost.hpp"

int main() {
  fw::semihost::write("FIXEL hanging on purpose\n");
  for (;;) __asm__ volatile("wfi");
}
