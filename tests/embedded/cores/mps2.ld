/* Memory of the per-core check's Cortex-M4 and M4F images on QEMU's mps2-an386: 256 KiB of its flash, 64 KiB RAM. */
MEMORY {
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 256K
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 64K
}
INCLUDE sections_arm.ld
