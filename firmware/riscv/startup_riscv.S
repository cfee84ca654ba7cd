/* RISC-V (RV32, machine mode, no OS) entry: the first code of the image, placed at the
 * start of FLASH by sections.ld (KEEP(*(.vectors))), which QEMU's virt machine jumps to
 * with `-bios none`. Sets the global pointer (linker relaxation of small data), the stack
 * (the top of RAM, from the linker script) and the trap vector, then runs the C++ reset
 * code (start_riscv.cpp). Only hart 0 runs; QEMU's virt starts one hart unless -smp says
 * otherwise, and any other hart parks here. */
    .section .vectors, "ax"
    .global _start
    .type _start, @function
_start:
    .option push
    .option norelax
    la gp, __global_pointer$
    .option pop
    csrr t0, mhartid
    bnez t0, 2f
    la sp, __stack_top
    la t0, fw_riscv_trap_entry
    csrw mtvec, t0            /* direct mode: the address is 4-byte aligned */
    call fw_riscv_reset       /* never returns */
2:  wfi
    j 2b
    .size _start, . - _start

/* Every trap (exception or interrupt) lands here: nothing in fixel's firmware enables an
 * interrupt, so it is a fault. The C++ handler reports mcause, mepc and mtval and exits. */
    .section .text.fw_riscv_trap_entry, "ax"
    .balign 4
    .global fw_riscv_trap_entry
    .type fw_riscv_trap_entry, @function
fw_riscv_trap_entry:
    la sp, __stack_top        /* the stack may be what failed: report from a fresh one */
    csrr a0, mcause
    csrr a1, mepc
    csrr a2, mtval
    call fw_riscv_trap_report
    .size fw_riscv_trap_entry, . - fw_riscv_trap_entry
