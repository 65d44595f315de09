/* Memory of the per-core check's RV32 image on QEMU's sifive_e: code in the XIP flash where the reset jumps
   (0x20400000), 16 KiB of data RAM (DTIM) at 0x80000000. */
MEMORY {
  FLASH (rx) : ORIGIN = 0x20400000, LENGTH = 4M
  RAM (rwx)  : ORIGIN = 0x80000000, LENGTH = 16K
}
ENTRY(_start)
SECTIONS {
  .text : {
    KEEP(*(.text.start))
    *(.text*)
    *(.rodata*)
    *(.srodata*)
    . = ALIGN(4);
  } > FLASH
  __data_load__ = LOADADDR(.data);
  .data : {
    __data_start__ = .;
    *(.data*)
    *(.sdata*)
    . = ALIGN(4);
    __data_end__ = .;
  } > RAM AT > FLASH
  .bss (NOLOAD) : {
    __bss_start__ = .;
    *(.bss*)
    *(.sbss*)
    *(COMMON)
    . = ALIGN(4);
    __bss_end__ = .;
  } > RAM
  __stack_top__ = ORIGIN(RAM) + LENGTH(RAM);
  __global_pointer$ = __data_start__ + 0x800;
}
