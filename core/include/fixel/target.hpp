// What the target core can do in one instruction, for the exact arithmetic helpers that
// pick a cheaper method per target (fixed.hpp, recip.hpp, the span loop). Every method gives
// the same integers, so images stay bit-identical between host and MCU; only the cost differs.
// Owns the feature macros below and the intrinsics every part of the core uses: the bit
// counts (clz32, clz64, even_clz32) and the overflow-checked add (add_overflows): nothing
// else in core/ calls __builtin_clz or __builtin_add_overflow. Also the memory barrier and
// the shared-word accesses between cores (FIXEL_MEMORY_BARRIER, shared_load, shared_store)
// that band_merge.hpp builds on.
#pragma once

#include <stdint.h>

// ARMv6-M (Cortex-M0/M0+) and ARMv8-M baseline: MULS is 32x32->32 (a 64-bit product is an
// __aeabi_lmul call), there is no CLZ (__builtin_clz is a call), and a 64-bit shift by a
// variable is a library call.
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
#define FIXEL_ARM_BASELINE 1
#else
#define FIXEL_ARM_BASELINE 0
#endif

// Cores without a divide instruction (Cortex-M0, ARM926; RISC-V without the M extension, such
// as RV32EC): a 32-bit division is a library call of some 50-100 instructions.
#if (defined(__ARM_ARCH) && !defined(__ARM_FEATURE_IDIV)) || (defined(__riscv) && !defined(__riscv_div))
#define FIXEL_NO_DIVIDE 1
#else
#define FIXEL_NO_DIVIDE 0
#endif

// Cores without a count-leading-zeros instruction, where __builtin_clz is a libgcc call
// (__clzsi2, a table lookup of about 15 instructions): ARMv6-M, and RISC-V without Zbb (base
// RV32IMC: the ESP32-C3, CH32V). A shift search of a few compares gives the same value.
#if FIXEL_ARM_BASELINE || (defined(__riscv) && !defined(__riscv_zbb))
#define FIXEL_NO_CLZ 1
#else
#define FIXEL_NO_CLZ 0
#endif

// RISC-V RV32IMC needs nothing else here: MUL/MULH/MULHU give the 32x32->64 product inline
// (FIXEL_ARM_BASELINE is 0 there), DIV/DIVU divide 32 bits, and a 64-bit shift by a variable
// is an inline branch sequence. Like every 32-bit core it calls libgcc for a 64-bit division
// (__divdi3, as the Cortex-M3 calls __aeabi_ldivmod).

// 64-bit targets: 64-bit products, shifts and divisions are single instructions.
#if defined(__LP64__) || defined(_WIN64)
#define FIXEL_64BIT 1
#else
#define FIXEL_64BIT 0
#endif

// A full memory barrier between cores: every load and store before it is observed by the other
// core before any after it. DMB on ARMv6-M (RP2040's M0+), ARMv7-M and ARMv8-M (M33), FENCE on
// RISC-V, the compiler's fence elsewhere (the host); on older ARM cores (ARM926, single core)
// only the compiler is stopped from reordering. A port with other needs defines it first.
#ifndef FIXEL_MEMORY_BARRIER
#if defined(__aarch64__)
// AArch64 (64-bit Raspberry Pi Linux): DMB takes a domain; inner shareable covers every core.
#define FIXEL_MEMORY_BARRIER() __asm__ volatile("dmb ish" ::: "memory")
#elif defined(__ARM_ARCH) && (__ARM_ARCH >= 7 || defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__))
#define FIXEL_MEMORY_BARRIER() __asm__ volatile("dmb" ::: "memory")
#elif defined(__ARM_ARCH)
#define FIXEL_MEMORY_BARRIER() __asm__ volatile("" ::: "memory")
#elif defined(__riscv)
#define FIXEL_MEMORY_BARRIER() __asm__ volatile("fence rw, rw" ::: "memory")
#else
#define FIXEL_MEMORY_BARRIER() __atomic_thread_fence(__ATOMIC_SEQ_CST)
#endif
#endif

namespace fixel {

// A 32-bit word that two cores share: shared_store publishes (everything written before it is
// visible to a core that then reads the new value), shared_load acquires (what it reads after
// is at least as new as what the writer published). An aligned word load or store is a single
// LDR/STR on every target (no lock, no library call); the barrier gives the order.
inline uint32_t shared_load(const uint32_t* p) noexcept {
  const uint32_t v = __atomic_load_n(p, __ATOMIC_RELAXED);
  FIXEL_MEMORY_BARRIER();
  return v;
}
inline void shared_store(uint32_t* p, uint32_t v) noexcept {
  FIXEL_MEMORY_BARRIER();
  __atomic_store_n(p, v, __ATOMIC_RELAXED);
}

// Leading zeros of a non-zero x by a shift search: the value of the CLZ instruction,
// inline, for cores without one (FIXEL_NO_CLZ; there __builtin_clz is a __clzsi2 call). Three
// halving steps leave x >= 2^28; the top four bits finish it from a table (kEven: rounded down
// to even, one compare instead). Always defined, so that the host tests compare it with the
// instruction.
struct NibbleClz {
  uint8_t v[16];  // leading zeros of a 4-bit value (4 for 0, never read)
};
inline constexpr NibbleClz kNibbleClz = {{4, 3, 2, 2, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0}};
template <bool kEven>
__attribute__((always_inline)) constexpr int clz_search(uint32_t x) noexcept {
  int n = 0;
  if (x < (1u << 16)) {
    x <<= 16;
    n += 16;
  }
  if (x < (1u << 24)) {
    x <<= 8;
    n += 8;
  }
  if (x < (1u << 28)) {
    x <<= 4;
    n += 4;
  }
  if (kEven) return x < (1u << 30) ? n + 2 : n;
  return n + kNibbleClz.v[x >> 28];
}
__attribute__((always_inline)) constexpr int clz32_search(uint32_t x) noexcept { return clz_search<false>(x); }
__attribute__((always_inline)) constexpr int even_clz32_search(uint32_t v) noexcept { return clz_search<true>(v); }

// Leading zeros of a non-zero x: the instruction, or the search where there is none.
__attribute__((always_inline)) constexpr int clz32_nonzero(uint32_t x) noexcept {
#if FIXEL_NO_CLZ
  return clz32_search(x);
#else
  return __builtin_clz(x);
#endif
}
// clz(v) & ~1 for v != 0: the even shift that puts v in [2^30, 2^32) (a square root's
// normalisation).
__attribute__((always_inline)) constexpr int even_clz32(uint32_t v) noexcept {
#if FIXEL_NO_CLZ
  return even_clz32_search(v);
#else
  return __builtin_clz(v) & ~1;
#endif
}

// Leading zeros: 32 for 0, and 64 for 0.
constexpr int clz32(uint32_t x) noexcept { return x == 0 ? 32 : clz32_nonzero(x); }
constexpr int clz64(uint64_t x) noexcept {
#if FIXEL_64BIT
  return x == 0 ? 64 : __builtin_clzll(x);
#else
  const uint32_t hi = static_cast<uint32_t>(x >> 32);
  return hi != 0 ? clz32_nonzero(hi) : 32 + clz32(static_cast<uint32_t>(x));
#endif
}

// *r = a + b (modulo 2^64); true when the exact sum does not fit (the add and its overflow
// flag, or the two-word add and a sign test on 32-bit cores).
__attribute__((always_inline)) constexpr bool add_overflows(int64_t a, int64_t b, int64_t* r) noexcept {
  return __builtin_add_overflow(a, b, r);
}

}  // namespace fixel
