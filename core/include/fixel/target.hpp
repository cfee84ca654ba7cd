// What the target core can do in one instruction, for the exact arithmetic helpers that
// pick a cheaper method per target (fixed.hpp, recip.hpp, the span loop). Every method gives
// the same integers, so images stay bit-identical between host and MCU; only the cost differs.
#pragma once

// ARMv6-M (Cortex-M0/M0+) and ARMv8-M baseline: MULS is 32x32->32 (a 64-bit product is an
// __aeabi_lmul call), there is no CLZ (__builtin_clz is a call), and a 64-bit shift by a
// variable is a library call.
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
#define FIXEL_ARM_BASELINE 1
#else
#define FIXEL_ARM_BASELINE 0
#endif

// ARM cores without a divide instruction (Cortex-M0, ARM926): a 32-bit division is a library
// call of some 50-100 instructions.
#if defined(__ARM_ARCH) && !defined(__ARM_FEATURE_IDIV)
#define FIXEL_NO_DIVIDE 1
#else
#define FIXEL_NO_DIVIDE 0
#endif

// 64-bit targets: 64-bit products, shifts and divisions are single instructions.
#if defined(__LP64__) || defined(_WIN64)
#define FIXEL_64BIT 1
#else
#define FIXEL_64BIT 0
#endif
