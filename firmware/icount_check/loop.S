/* fw_icount_loop(n): exactly 2 instructions per iteration (subs + bne), plus
 * the bx lr; valid Thumb-1, so it runs the same on M0, M3 and M4. n >= 1. */
    .syntax unified
    .thumb
    .section .text.fw_icount_loop, "ax"
    .global fw_icount_loop
    .type fw_icount_loop, %function
    .thumb_func
fw_icount_loop:
1:  subs r0, r0, #1
    bne 1b
    bx lr
    .size fw_icount_loop, . - fw_icount_loop
