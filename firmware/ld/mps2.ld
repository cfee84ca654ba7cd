/* ARM MPS2 AN385 (M3) / AN386 (M4): 4 MiB ZBT SSRAM1 at 0 for code, 4 MiB
 * SSRAM2/3 at 0x20000000 for data. The benchmark harness runs here. */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
__min_stack = 8K;
ENTRY(Reset_Handler)
INCLUDE sections.ld
