/* fw_icount_loop(n): exactly 2 instructions per iteration (addi + bnez), plus the ret;
 * RV32I, the RISC-V counterpart of firmware/icount_check/loop.S. n >= 1. */
    .section .text.fw_icount_loop, "ax"
    .global fw_icount_loop
    .type fw_icount_loop, @function
fw_icount_loop:
1:  addi a0, a0, -1
    bnez a0, 1b
    ret
    .size fw_icount_loop, . - fw_icount_loop
