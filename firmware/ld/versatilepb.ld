/* ARM Versatile PB (ARM926EJ-S, run with -m 64): SDRAM from 0. QEMU's -kernel
 * loads the ELF at 0x10000 and jumps to _start; the image runs from RAM (4 MiB
 * of it are used, so painting the stack stays cheap), so
 * FLASH and RAM are one region. The LCD frame buffer is placed by the app. */
MEMORY
{
    RAM (rwx) : ORIGIN = 0x00010000, LENGTH = 0x003F0000
}
REGION_ALIAS("FLASH", RAM);
__min_stack = 16K;
ENTRY(_start)
INCLUDE sections.ld
