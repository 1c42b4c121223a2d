/*
 * cortex-m4.ld — the project's linker script for qemu's mps2-an386
 * (Cortex-M4F) and, unchanged, mps2-an385 (Cortex-M3): code RAM at
 * 0x00000000 (the vector table is fetched from address 0), data RAM at
 * 0x20000000. In qemu both are plain RAM; on a real part CODE is flash.
 *
 * Budgets (checked at link time; a violation is a link error):
 *   RAM   .data + .bss + .stack  <= LM_RAM_BUDGET  = 64 KiB
 *         (the drop scenarios use a few hundred bytes; the full gymnast
 *         model's state is expected to be a few KiB)
 *   stack fixed LM_STACK_SIZE    =  8 KiB, a NOLOAD section (no heap at all:
 *         the space above .bss is the stack and nothing else)
 *   code  vectors + .text + .rodata + .data image <= LM_CODE_BUDGET = 256 KiB
 *   heap  none: linking malloc/free/calloc/realloc/_sbrk is an error
 *
 * Symbols used by tests/target/startup.c: _sidata (load address of .data),
 * _sdata/_edata, _sbss/_ebss, _sstack/_estack (the initial SP).
 */
OUTPUT_FORMAT("elf32-littlearm")
OUTPUT_ARCH(arm)
ENTRY(lm_reset_handler)

/* overridable with -Wl,--defsym=NAME=VALUE (tests/sh/target.sh does, to
 * prove the assertions below fire) */
LM_RAM_BUDGET  = DEFINED(LM_RAM_BUDGET)  ? LM_RAM_BUDGET  : 64K;
LM_STACK_SIZE  = DEFINED(LM_STACK_SIZE)  ? LM_STACK_SIZE  : 8K;
LM_CODE_BUDGET = DEFINED(LM_CODE_BUDGET) ? LM_CODE_BUDGET : 256K;

MEMORY
{
    CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

SECTIONS
{
    .vectors :
    {
        KEEP(*(.vectors))
    } > CODE

    .text :
    {
        *(.text .text.*)
        *(.glue_7 .glue_7t .vfp11_veneer .v4_bx)
    } > CODE

    .rodata :
    {
        . = ALIGN(8);
        *(.rodata .rodata.*)
        . = ALIGN(8);
    } > CODE

    /* unwind index (libgcc helpers may carry one; nothing here unwinds) */
    .ARM.exidx :
    {
        *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    } > CODE

    .data : ALIGN(8)
    {
        _sdata = .;
        *(.data .data.*)
        . = ALIGN(8);
        _edata = .;
    } > RAM AT > CODE
    _sidata = LOADADDR(.data);

    .bss (NOLOAD) : ALIGN(8)
    {
        _sbss = .;
        *(.bss .bss.* COMMON)
        . = ALIGN(8);
        _ebss = .;
    } > RAM

    .stack (NOLOAD) : ALIGN(8)
    {
        _sstack = .;
        . = . + LM_STACK_SIZE;
        _estack = .;
    } > RAM

    /* nothing of a hosted C runtime */
    /DISCARD/ :
    {
        *(.init) *(.fini) *(.init_array*) *(.fini_array*) *(.preinit_array*)
        *(.ctors) *(.dtors) *(.eh_frame) *(.comment) *(.ARM.attributes.discard)
    }
}

ASSERT(ADDR(.vectors) == 0, "cortex-m4.ld: the vector table must be at address 0")
ASSERT(SIZEOF(.vectors) >= 16 * 4, "cortex-m4.ld: vector table missing (tests/target/startup.c not linked?)")
ASSERT(_estack - _sdata <= LM_RAM_BUDGET,
       "cortex-m4.ld: RAM budget exceeded (.data + .bss + .stack > LM_RAM_BUDGET)")
ASSERT(SIZEOF(.vectors) + SIZEOF(.text) + SIZEOF(.rodata) + SIZEOF(.ARM.exidx) + SIZEOF(.data) <= LM_CODE_BUDGET,
       "cortex-m4.ld: code budget exceeded (vectors + text + rodata + data image > LM_CODE_BUDGET)")
ASSERT(!DEFINED(malloc) && !DEFINED(free) && !DEFINED(calloc) && !DEFINED(realloc) &&
       !DEFINED(_sbrk) && !DEFINED(_malloc_r) && !DEFINED(sbrk),
       "cortex-m4.ld: heap linked in (malloc/free/calloc/realloc/_sbrk): the core must not allocate")
