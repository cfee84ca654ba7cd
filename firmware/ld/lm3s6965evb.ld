/* TI Stellaris LM3S6965 (QEMU lm3s6965evb): 256 KiB flash at 0, 64 KiB SRAM. */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 256K
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 64K
}
__min_stack = 2K;
ENTRY(Reset_Handler)
INCLUDE sections.ld
