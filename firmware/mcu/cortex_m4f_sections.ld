/* The sections of a Cortex-M4F image, after the MEMORY regions VECTORS (where the processor finds
   its vector table at reset; an alias of FLASH where nothing lies between), FLASH and RAM and
   STACK_SIZE of the board's script: vector table first (the processor's sixteen entries, then the
   chip's interrupts, if the image has them), code and constants, .data loaded from flash and
   copied by the reset handler, .bss zeroed by it, then the heap (start-up allocations only) up to
   the stack, which fills the top of RAM and is painted at reset for its high-water mark. */
ENTRY(Reset_Handler)

SECTIONS
{
  .isr_vector : { KEEP(*(.isr_vector)) KEEP(*(.isr_vector.irq)) } > VECTORS

  .text :
  {
    *(.text*)
    KEEP(*(.init))
    KEEP(*(.fini))
    *(.rodata*)
    . = ALIGN(4);
  } > FLASH

  .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
  .ARM.exidx :
  {
    __exidx_start = .;
    *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    __exidx_end = .;
  } > FLASH

  .preinit_array : { PROVIDE_HIDDEN(__preinit_array_start = .); KEEP(*(.preinit_array*)); PROVIDE_HIDDEN(__preinit_array_end = .); } > FLASH
  .init_array :
  {
    PROVIDE_HIDDEN(__init_array_start = .);
    KEEP(*(SORT(.init_array.*)))
    KEEP(*(.init_array*))
    PROVIDE_HIDDEN(__init_array_end = .);
  } > FLASH
  .fini_array : { PROVIDE_HIDDEN(__fini_array_start = .); KEEP(*(SORT(.fini_array.*))); KEEP(*(.fini_array*)); PROVIDE_HIDDEN(__fini_array_end = .); } > FLASH

  .data :
  {
    . = ALIGN(4);
    _sdata = .;
    *(.data*)
    . = ALIGN(4);
    _edata = .;
  } > RAM AT > FLASH
  _sidata = LOADADDR(.data);

  .bss (NOLOAD) :
  {
    . = ALIGN(4);
    _sbss = .;
    *(.bss*)
    *(COMMON)
    . = ALIGN(4);
    _ebss = .;
  } > RAM

  /* newlib's _sbrk grows the heap from `end`. */
  . = ALIGN(8);
  PROVIDE(end = .);
  PROVIDE(_end = .);
  PROVIDE(__end__ = .);

  _estack = ORIGIN(RAM) + LENGTH(RAM);
  _sstack = _estack - STACK_SIZE;
  __heap_limit = _sstack;
  ASSERT(_sstack >= _ebss, "RAM overflow: .data, .bss and the stack do not fit")
}
