// See runtime.hpp. Linker-script symbols come from firmware/ld/sections.ld.
#include "runtime.hpp"

#include <string.h>

#include "semihost.hpp"

extern "C" {
extern uint32_t __data_load[], __data_start[], __data_end[];
extern uint32_t __bss_start[], __bss_end[];
extern uint32_t __stack_limit[], __stack_top[];
extern uint32_t __ram_start[], __ram_end[];
typedef void (*fw_ctor)();
extern fw_ctor __init_array_start[], __init_array_end[];
}

namespace fw {
namespace {
constexpr uint32_t kPaint = 0xF1CE57ACu;  // stack paint word
uint32_t addr(const void* p) { return reinterpret_cast<uint32_t>(p); }
}  // namespace
uint32_t addr_of(const void* p) { return addr(p); }
namespace {
}  // namespace

uint32_t stack_size_bytes() { return addr(__stack_top) - addr(__stack_limit); }
uint32_t data_size_bytes() { return addr(__data_end) - addr(__data_start); }
uint32_t bss_size_bytes() { return addr(__bss_end) - addr(__bss_start); }

void paint_stack() {
  // Everything more than 64 bytes below this frame is unused at this point.
  volatile uint32_t* p = __stack_limit;
  const uint32_t stop = addr(__builtin_frame_address(0)) - 64u;
  while (addr(const_cast<uint32_t*>(p)) < stop) *p++ = kPaint;
}

bool stack_overflowed() { return *static_cast<volatile uint32_t*>(__stack_limit) != kPaint; }

uint32_t stack_high_water_bytes() {
  const volatile uint32_t* p = __stack_limit;
  while (p < __stack_top && *p == kPaint) ++p;
  return addr(__stack_top) - addr(const_cast<const uint32_t*>(p));
}

void report_memory() {
  namespace sh = fw::semihost;
  sh::write("FIXEL MEM data=");
  sh::write_dec(data_size_bytes());
  sh::write(" bss=");
  sh::write_dec(bss_size_bytes());
  sh::write(" stack_used=");
  sh::write_dec(stack_high_water_bytes());
  sh::write(" stack_size=");
  sh::write_dec(stack_size_bytes());
  sh::write(" ram=");
  sh::write_dec(addr(__ram_end) - addr(__ram_start));
  sh::write("\n");
}

}  // namespace fw

extern "C" [[noreturn]] void fw_start() {
  if (fw::addr_of(__data_load) != fw::addr_of(__data_start)) {
    memcpy(__data_start, __data_load, fw::data_size_bytes());
  }
  memset(__bss_start, 0, fw::bss_size_bytes());
  for (fw_ctor* c = __init_array_start; c != __init_array_end; ++c) (*c)();
  const int rc = main();
  fw::semihost::exit(rc);
}

// The core is built with -fno-exceptions; these keep libstdc++'s support
// code (and its heap) out of the image.
extern "C" void __cxa_pure_virtual() { fw::semihost::exit(4); }

namespace fw {
void frame_done_and_idle() {
  fw::semihost::write("FIXEL FRAME DONE\n");
  for (;;) {
#if (defined(__ARM_ARCH_PROFILE) && __ARM_ARCH_PROFILE == 'M') || defined(__riscv)
    __asm__ volatile("wfi");
#else
    // ARM926: CP15 wait for interrupt.
    __asm__ volatile("mcr p15, 0, %0, c7, c0, 4" : : "r"(0) : "memory");
#endif
  }
}
}  // namespace fw
