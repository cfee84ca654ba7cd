/* nRF51822 (QEMU microbit): 256 KiB flash at 0, 16 KiB SRAM. Everything the
 * renderer needs (.data + .bss + stack) must fit the 16 KiB. */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 256K
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 16K
}
__min_stack = 1K;
ENTRY(Reset_Handler)
INCLUDE sections.ld
