/* QEMU riscv32 virt with -bios none: DRAM at 0x80000000 (128 MiB by default), where the
 * reset code jumps. The image runs where QEMU loaded it: the first 4 MiB hold code and
 * constants (FLASH here: nothing writes them), the next 4 MiB are data, bss and stack, the
 * same sizes as the mps2 boards, so the benchmark harness fits both. */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x80000000, LENGTH = 4M
    RAM   (rwx) : ORIGIN = 0x80400000, LENGTH = 4M
}
__min_stack = 8K;
ENTRY(_start)
INCLUDE sections.ld
