// See sse200.hpp.
#include "sse200.hpp"

namespace fw::an521 {
namespace {
inline volatile uint32_t& reg(uint32_t a) { return *reinterpret_cast<volatile uint32_t*>(a); }
constexpr uint32_t kSysCtl = 0x50021000u;
constexpr uint32_t kInitSvtor1 = kSysCtl + 0x114u, kCpuWait = kSysCtl + 0x118u;
}  // namespace

void start_core1(const void* vectors) {
  reg(kInitSvtor1) = static_cast<uint32_t>(reinterpret_cast<uintptr_t>(vectors));
  __asm__ volatile("dsb" ::: "memory");  // everything core 0 wrote is visible before core 1 runs
  reg(kCpuWait) = reg(kCpuWait) & ~2u;
}

void wait_event(void*) { __asm__ volatile("wfe" ::: "memory"); }
void send_event(void*) { __asm__ volatile("sev" ::: "memory"); }

}  // namespace fw::an521
