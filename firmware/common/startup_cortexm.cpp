// Cortex-M (M0/M3/M4) entry: the vector table, Reset_Handler, and a HardFault
// handler that reports the faulting PC over semihosting and exits with 3, so a
// crash fails its QEMU test at once instead of hanging until the timeout.
// Every other exception reports its number and exits with 5.
#include <stdint.h>

#include "runtime.hpp"
#include "semihost.hpp"

extern "C" {
extern uint32_t __stack_top[];
[[noreturn]] void Reset_Handler();
void HardFault_Handler();
void Default_Handler();
void SysTick_Handler() __attribute__((weak, alias("Default_Handler")));
[[noreturn]] void fw_fault_report(const uint32_t* frame, uint32_t exc_return);
}

namespace {
using Vector = void (*)();
constexpr int kVectors = 16 + 32;  // system exceptions + 32 IRQs (all boards here)
}  // namespace

// Placed first in flash by sections.ld (KEEP(*(.vectors))).
__attribute__((section(".vectors"), used)) const Vector g_vectors[kVectors] = {
    reinterpret_cast<Vector>(__stack_top),
    Reset_Handler,
    Default_Handler,    // NMI
    HardFault_Handler,  // HardFault
    Default_Handler,    // MemManage
    Default_Handler,    // BusFault
    Default_Handler,    // UsageFault
    nullptr, nullptr, nullptr, nullptr,
    Default_Handler,    // SVCall
    Default_Handler,    // DebugMon
    nullptr,
    Default_Handler,    // PendSV
    SysTick_Handler,
    // IRQs: zero-initialised slots fall through to Default_Handler below.
    Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
    Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
    Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
    Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
    Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
    Default_Handler, Default_Handler, Default_Handler, Default_Handler, Default_Handler,
    Default_Handler, Default_Handler,
};

extern "C" [[noreturn]] void Reset_Handler() {
  fw::paint_stack();
  fw_start();
}

// Finds the exception frame (MSP or PSP, from EXC_RETURN bit 2) and hands it
// over. Thumb-1 only, so the same code serves the M0.
extern "C" __attribute__((naked)) void HardFault_Handler() {
  __asm__ volatile(
      "movs r0, #4\n"
      "mov r1, lr\n"
      "tst r0, r1\n"
      "beq 1f\n"
      "mrs r0, psp\n"
      "b 2f\n"
      "1: mrs r0, msp\n"
      "2: ldr r2, =fw_fault_report\n"
      "bx r2\n"
      ".ltorg\n");
}

extern "C" [[noreturn]] void fw_fault_report(const uint32_t* frame, uint32_t exc_return) {
  namespace sh = fw::semihost;
  // Stacked frame: r0 r1 r2 r3 r12 lr pc xpsr.
  sh::write("FIXEL HARDFAULT pc=0x");
  sh::write_hex(frame[6], 8);
  sh::write(" lr=0x");
  sh::write_hex(frame[5], 8);
  sh::write(" xpsr=0x");
  sh::write_hex(frame[7], 8);
  sh::write(" exc_return=0x");
  sh::write_hex(exc_return, 8);
  if (fw::stack_overflowed()) sh::write(" stack_overflow=1 (the stack ran into .bss)");
  sh::write("\n");
  sh::exit(3);
}

extern "C" void Default_Handler() {
  uint32_t ipsr;
  __asm__ volatile("mrs %0, ipsr" : "=r"(ipsr));
  fw::semihost::write("FIXEL UNEXPECTED EXCEPTION ");
  fw::semihost::write_dec(ipsr & 0x1FFu);
  fw::semihost::write("\n");
  fw::semihost::exit(5);
}
