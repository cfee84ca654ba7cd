// Forced into every core source of the aarch64 guest's core archive (CMakeLists.txt beside
// this file): AArch64's DMB takes a domain, and fixel/target.hpp's ARM barrier ("dmb", for
// Cortex-M) does not assemble there. The core lets a port define the barrier first; this is
// that port's: inner shareable, loads and stores.
#pragma once
#define FIXEL_MEMORY_BARRIER() __asm__ volatile("dmb ish" ::: "memory")
