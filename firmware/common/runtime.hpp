// The C++ runtime start shared by every board: .data copy, .bss clear,
// static constructors, main(), exit over semihosting. The per-core entry
// (startup_cortexm.cpp, startup_arm926.S, riscv/startup_riscv.S) sets up the stack and calls
// fw_start(). Also the stack-paint measurement (memory budget reports).
#pragma once
#include <stdint.h>

extern "C" [[noreturn]] void fw_start();
extern "C" int main();

namespace fw {

// The stack region from the linker script: [stack_limit, stack_top).
uint32_t stack_size_bytes();
// Fills the unused part of the stack (below the caller's frame) with a
// pattern; called first thing at reset.
void paint_stack();
// Deepest stack use since paint_stack(), in bytes: the stack top minus the
// lowest word that no longer holds the pattern.
uint32_t stack_high_water_bytes();
// True when the lowest stack word no longer holds the paint: the stack has
// reached the end of .bss (and probably overwritten it). The fault handlers
// report it.
bool stack_overflowed();
// Sizes of .data and .bss from the linker script symbols.
uint32_t data_size_bytes();
uint32_t bss_size_bytes();

// Prints "FIXEL MEM data=<n> bss=<n> stack_used=<n> stack_size=<n> ram=<n>"
// on the semihosting console (ram = the board's RAM region length).
void report_memory();

// The address of p as an integer (linker symbols, registers).
uint32_t addr_of(const void* p);

}  // namespace fw

namespace fw {
// Prints "FIXEL FRAME DONE\n" and sleeps until QEMU is told to quit: the
// display boards' tests take their screendump after this line (a semihosting
// exit would end QEMU before the monitor could read the display).
[[noreturn]] void frame_done_and_idle();
}  // namespace fw
