/* Linker script of the PIL test image for QEMU's mps2-an500 board (Arm Cortex-M7).
 *
 * QEMU's AN500 model has 4 MiB of ZBT SSRAM1 at 0x00000000 (used here as the code
 * region, where the core fetches its vector table on reset) and 4 MiB of ZBT SSRAM2/3
 * at 0x20000000 (data). The image is loaded as an ELF: every loadable section goes to
 * its load address (LMA); .data is loaded into the code region and copied to RAM by the
 * reset handler, as it would be from flash.
 *
 * No heap is provided on purpose: there is no `end`/`_end` symbol and no heap region, so
 * anything that drags in malloc (through _sbrk) cannot link.
 */

MEMORY
{
  CODE (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
  RAM  (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

ENTRY(Reset_Handler)

/* Main stack at the top of RAM, growing down. */
__stack_size = 64K;
__stack_top = ORIGIN(RAM) + LENGTH(RAM);

SECTIONS
{
  .vectors ORIGIN(CODE) :
  {
    KEEP(*(.vectors))
  } > CODE

  .text :
  {
    *(.text .text.* .gnu.linkonce.t.*)
    *(.rodata .rodata.* .gnu.linkonce.r.*)
    . = ALIGN(8);
  } > CODE

  /* Unwind tables: emitted (as "cannot unwind" markers) even without exceptions. */
  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > CODE
  .ARM.exidx :
  {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > CODE

  /* Constructors of objects with static storage, run by the reset handler. */
  .preinit_array :
  {
    . = ALIGN(4);
    __preinit_array_start = .;
    KEEP(*(.preinit_array))
    __preinit_array_end = .;
  } > CODE
  .init_array :
  {
    . = ALIGN(4);
    __init_array_start = .;
    KEEP(*(SORT_BY_INIT_PRIORITY(.init_array.*)))
    KEEP(*(.init_array))
    __init_array_end = .;
  } > CODE
  /* The image never returns from main through exit(): destructors are not run. */
  .fini_array :
  {
    KEEP(*(SORT_BY_INIT_PRIORITY(.fini_array.*)))
    KEEP(*(.fini_array))
  } > CODE

  .data :
  {
    . = ALIGN(8);
    __data_start = .;
    *(.data .data.* .gnu.linkonce.d.*)
    . = ALIGN(8);
    __data_end = .;
  } > RAM AT > CODE
  __data_load = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(8);
    __bss_start = .;
    *(.bss .bss.* .gnu.linkonce.b.* COMMON)
    . = ALIGN(8);
    __bss_end = .;
  } > RAM

  /* The stack grows down from __stack_top; keep __stack_size free above .bss. */
  ASSERT(__bss_end + __stack_size <= __stack_top, "RAM overflow: .data + .bss + stack exceed RAM")

  /DISCARD/ : { *(.note.GNU-stack) *(.gnu_debuglink) }
}
