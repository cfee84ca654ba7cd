/* Common output sections for every fixel firmware image. The board script
 * defines MEMORY regions FLASH and RAM (the same region where the image runs
 * from RAM, e.g. versatilepb) and __min_stack, then INCLUDEs this file.
 * The stack takes all RAM above .bss, so the stack-paint high-water mark
 * (runtime.cpp) says how much of the board's RAM is really left. There is no
 * heap: nothing in fixel allocates. */

SECTIONS
{
    .text : ALIGN(4)
    {
        KEEP(*(.vectors))
        *(.text.startup .text.startup.*)
        *(.text .text.*)
        *(.glue_7 .glue_7t .vfp11_veneer .v4_bx)
        *(.rodata .rodata.*)
        *(.srodata .srodata.*)
        . = ALIGN(4);
        __init_array_start = .;
        KEEP(*(SORT(.init_array.*)))
        KEEP(*(.init_array))
        __init_array_end = .;
        . = ALIGN(4);
    } > FLASH

    .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
    .ARM.exidx : { __exidx_start = .; *(.ARM.exidx* .gnu.linkonce.armexidx.*) __exidx_end = .; } > FLASH

    .data : ALIGN(4)
    {
        __data_start = .;
        *(.data .data.*)
        __sdata_start = .;
        *(.sdata .sdata.*)
        . = ALIGN(4);
        __data_end = .;
    } > RAM AT > FLASH
    __data_load = LOADADDR(.data);

    .bss (NOLOAD) : ALIGN(4)
    {
        __bss_start = .;
        *(.sbss .sbss.* .scommon)
        *(.bss .bss.* COMMON)
        . = ALIGN(8);
        __bss_end = .;
    } > RAM

    /* RISC-V: gp-relative addressing reaches +-2 KiB around gp, over .sdata and .sbss
     * (the startup code loads gp; on ARM nothing refers to it). */
    PROVIDE(__global_pointer$ = __sdata_start + 0x800);

    __ram_start = ORIGIN(RAM);
    __ram_end = ORIGIN(RAM) + LENGTH(RAM);
    __stack_limit = __bss_end;
    __stack_top = __ram_end;
    ASSERT(__stack_top - __stack_limit >= __min_stack, "fixel: less RAM left for the stack than __min_stack")

    /DISCARD/ : { *(.ARM.attributes) *(.comment) *(.note*) }
}
