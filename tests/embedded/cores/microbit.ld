/* Memory of the per-core check's Cortex-M0 image on QEMU's micro:bit (nRF51822): 256 KiB flash at 0, 16 KiB RAM. */
MEMORY {
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 256K
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 16K
}
INCLUDE sections_arm.ld
