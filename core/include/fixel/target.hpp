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
