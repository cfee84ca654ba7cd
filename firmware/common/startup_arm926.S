/* ARM926EJ-S (versatilepb) entry, ARM state. QEMU's -kernel jumps to _start in
 * SVC mode with the MMU and caches off. We set one stack per mode that can
 * trap, install an exception vector table at address 0 (SDRAM on versatilepb)
 * whose abort/undefined handlers report over semihosting and exit non-zero,
 * then run the common C++ start (runtime.cpp). */
    .syntax unified
    .arm
    .section .text.startup, "ax"
    .global _start
_start:
    /* Abort and undefined modes get 256 bytes each below the SVC stack. */
    msr cpsr_c, #0xD7          /* ABT, IRQ/FIQ masked */
    ldr sp, =__stack_top
    msr cpsr_c, #0xDB          /* UND */
    ldr sp, =__stack_top
    sub sp, sp, #256
    msr cpsr_c, #0xD3          /* SVC */
    ldr sp, =__stack_top
    sub sp, sp, #512
    /* Copy the vector table (8 branch slots + 8 literal words) to 0. */
    ldr r0, =fw_arm_vectors
    mov r1, #0
    mov r2, #16
1:  ldr r3, [r0], #4
    str r3, [r1], #4
    subs r2, r2, #1
    bne 1b
    bl fw_arm926_c_start
2:  b 2b

    .align 2
fw_arm_vectors:
    ldr pc, [pc, #24]          /* reset */
    ldr pc, [pc, #24]          /* undefined */
    ldr pc, [pc, #24]          /* swi (semihosting is trapped by QEMU first) */
    ldr pc, [pc, #24]          /* prefetch abort */
    ldr pc, [pc, #24]          /* data abort */
    ldr pc, [pc, #24]          /* reserved */
    ldr pc, [pc, #24]          /* irq */
    ldr pc, [pc, #24]          /* fiq */
    .word _start
    .word fw_arm_trap_und
    .word fw_arm_trap_swi
    .word fw_arm_trap_pabt
    .word fw_arm_trap_dabt
    .word fw_arm_trap_other
    .word fw_arm_trap_other
    .word fw_arm_trap_other

fw_arm_trap_und:  mov r0, #1
    b fw_arm_trap_common
fw_arm_trap_swi:  mov r0, #2
    b fw_arm_trap_common
fw_arm_trap_pabt: mov r0, #3
    b fw_arm_trap_common
fw_arm_trap_dabt: mov r0, #4
    b fw_arm_trap_common
fw_arm_trap_other: mov r0, #5
fw_arm_trap_common:
    mov r1, lr
    bl fw_arm926_trap
3:  b 3b
    .ltorg
