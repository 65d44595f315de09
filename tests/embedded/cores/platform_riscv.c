/* model_check.c on a 32-bit RISC-V core under QEMU (sifive_e): reset (copy .data, zero .bss, paint the stack, main,
   exit through semihosting), semihosting text (start_riscv.S's imin_semihost) and minstret as the counter. */
#include <stdint.h>

#include "platform.h"

extern uint32_t __data_load__, __data_start__, __data_end__, __bss_start__, __bss_end__, __stack_top__;
int main(void);
int imin_semihost(int operation, const void* argument);

#define IMIN_STACK_PAINT 0xA5A5A5A5u

void platform_put(const char* text) { imin_semihost(0x04, text); } /* SYS_WRITE0 */

static void stop(int code) {
  /* SYS_EXIT with ADP_Stopped_ApplicationExit and the status (the 64-bit form takes a block on 32-bit cores). */
  const uint32_t block[2] = {0x20026u, (uint32_t)code};
  imin_semihost(0x20, block);
  for (;;) {
  }
}

uint32_t platform_counter(void) {
  /* csrr a0, minstret, as its encoding: the toolchain's default -march has no zicsr name to assemble it by. */
  register uint32_t v __asm__("a0");
  __asm__ volatile(".word 0xB0202573" : "=r"(v));
  return v;
}
uint32_t platform_instructions(uint32_t counted) { return counted; }

uint32_t platform_stack_used(void) {
  const uint32_t* p = &__bss_end__;
  while (p < &__stack_top__ && *p == IMIN_STACK_PAINT) ++p;
  return (uint32_t)((uintptr_t)&__stack_top__ - (uintptr_t)p);
}

void imin_reset(void) {
  uint32_t* source = &__data_load__;
  for (uint32_t* target = &__data_start__; target < &__data_end__;) *target++ = *source++;
  for (uint32_t* target = &__bss_start__; target < &__bss_end__;) *target++ = 0;
  uintptr_t here;
  __asm__ volatile("mv %0, sp" : "=r"(here));
  for (uint32_t* target = &__bss_end__; (uintptr_t)target < here - 64u;) *target++ = IMIN_STACK_PAINT;
  stop(main());
}
