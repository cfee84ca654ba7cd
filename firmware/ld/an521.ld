/* ARM MPS2 AN521 (SSE-200, two Cortex-M33), secure state: code in ZBT SSRAM1 through its
 * secure alias at 0x10000000 (both cores boot from INITSVTOR = 0x10000000), data in SSRAM2/3
 * at 0x38000000 (secure alias of 0x28000000, 4 MiB). Core 1's stack is a .bss array. */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x10000000, LENGTH = 4M
    RAM   (rwx) : ORIGIN = 0x38000000, LENGTH = 4M
}
__min_stack = 8K;
ENTRY(Reset_Handler)
INCLUDE sections.ld
