/* Entry of the per-core check's RISC-V image: the global and stack pointers, then imin_reset (platform_riscv.c); and the
   semihosting call (RISC-V semihosting: an uncompressed slli/ebreak/srai sequence, a0 = operation, a1 = argument). */
  .section .text.start, "ax"
  .globl _start
_start:
  .option push
  .option norelax
  la gp, __global_pointer$
  .option pop
  la sp, __stack_top__
  call imin_reset
1:
  j 1b

  .text
  .globl imin_semihost
  .balign 16
imin_semihost:
  .option push
  .option norvc
  slli x0, x0, 0x1f
  ebreak
  srai x0, x0, 7
  .option pop
  ret
