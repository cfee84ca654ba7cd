// Cortex-M (M0/M3/M4) entry: the vector table, Reset_Handler, and a HardFault
// handler that reports the faulting PC over semihosting and exits with 3, so a
// crash fails its QEMU test at once instead of hanging until the timeout.
// Every other exception reports its number and exits with 5. In an FPU build
// (hard float) Reset_Handler turns the FPU on first.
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

namespace {
[[noreturn]] inline void reset_body() {
  fw::paint_stack();
  fw_start();
}
}  // namespace

#if defined(__ARM_FP)
// An FPU build (-mfloat-abi=hard or softfp): GCC uses VFP registers even in integer code
// (vldr/vstr for 64-bit values), and the FPU is off after reset, so any such instruction
// would fault. CPACR (0xE000ED88) bits 20-23 give CP10/CP11 full access; the barriers make
// the change visible before the first C++ instruction, hence an asm entry.
// See docs/porting-hard-float.md.
extern "C" [[noreturn]] void fw_reset_fpu_on() { reset_body(); }

extern "C" __attribute__((naked)) void Reset_Handler() {
  __asm__ volatile(
      "ldr r0, =0xE000ED88\n"
      "ldr r1, [r0]\n"
      "orr r1, r1, #0x00F00000\n"
      "str r1, [r0]\n"
      "dsb\n"
      "isb\n"
      "b fw_reset_fpu_on\n"
      ".ltorg\n");
}
#else
extern "C" [[noreturn]] void Reset_Handler() { reset_body(); }
#endif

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
