/* model_check.c on an M-profile ARM core under QEMU: the vector table and reset (copy .data, zero .bss, paint the
   stack, main, exit through semihosting), semihosting text, and the instruction counter: SysTick on mps2-an386
   (Cortex-M4, M4F), TIMER0 on the micro:bit's nRF51 (Cortex-M0, where SysTick is absent). */
#include <stdint.h>

#include "platform.h"

extern uint32_t __data_load__, __data_start__, __data_end__, __bss_start__, __bss_end__, __stack_top__;
int main(void);

#define IMIN_STACK_PAINT 0xA5A5A5A5u

/* Semihosting (ARM DUI 0471): r0 = operation, r1 = argument, `bkpt 0xAB` on M-profile. */
static int semihost(int operation, const void* argument) {
  register int r0 __asm__("r0") = operation;
  register const void* r1 __asm__("r1") = argument;
  __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

void platform_put(const char* text) { semihost(0x04, text); } /* SYS_WRITE0 */

static void stop(int code) {
  const uint32_t block[2] = {0x20026u, (uint32_t)code}; /* ADP_Stopped_ApplicationExit */
  semihost(0x20, block);                                /* SYS_EXIT_EXTENDED */
  for (;;) {
  }
}

#if defined(IMIN_CHECK_NRF51)
#define TIMER0(offset) (*(volatile uint32_t*)(0x40008000u + (offset)))
static void counter_start(void) {
  TIMER0(0x504) = 0; /* MODE timer */
  TIMER0(0x508) = 3; /* BITMODE 32 bits */
  TIMER0(0x510) = 0; /* PRESCALER: 16 MHz */
  TIMER0(0x000) = 1; /* TASKS_START */
}
uint32_t platform_counter(void) {
  TIMER0(0x040) = 1; /* TASKS_CAPTURE[0] */
  return TIMER0(0x540);
}
uint32_t platform_instructions(uint32_t counted) { return (uint32_t)(((uint64_t)counted * 125u) / 2u); }
#else
#define SYST(offset) (*(volatile uint32_t*)(0xE000E010u + (offset)))
static void counter_start(void) {
  SYST(4) = 0xFFFFFFu; /* reload */
  SYST(8) = 0;
  SYST(0) = 5u; /* enable, processor clock, no interrupt */
}
/* SysTick counts down over 24 bits; the negation counts up (differences below 2^24 ticks). */
uint32_t platform_counter(void) { return (0u - SYST(8)) & 0xFFFFFFu; }
uint32_t platform_instructions(uint32_t counted) { return (counted & 0xFFFFFFu) * 40u; }
#endif

uint32_t platform_stack_used(void) {
  const uint32_t* p = &__bss_end__;
  while (p < &__stack_top__ && *p == IMIN_STACK_PAINT) ++p;
  return (uint32_t)((uintptr_t)&__stack_top__ - (uintptr_t)p);
}

void Reset_Handler(void) {
#if defined(__ARM_FP)
  /* A hard-float image (Cortex-M4F): full access to coprocessors 10 and 11, the FPU, before any float instruction. */
  *(volatile uint32_t*)0xE000ED88u |= 0xFu << 20;
  __asm__ volatile("dsb\n\tisb" ::: "memory");
#endif
  uint32_t* source = &__data_load__;
  for (uint32_t* target = &__data_start__; target < &__data_end__;) *target++ = *source++;
  for (uint32_t* target = &__bss_start__; target < &__bss_end__;) *target++ = 0;
  uint32_t here;
  __asm__ volatile("mov %0, sp" : "=r"(here));
  for (uint32_t* target = &__bss_end__; (uintptr_t)target < here - 64u;) *target++ = IMIN_STACK_PAINT;
  counter_start();
  stop(main());
}

void Fault_Handler(void) { stop(100); }

__attribute__((section(".vectors"), used)) void (*const imin_vectors[16])(void) = {(void (*)(void)) & __stack_top__,
                                                                                   Reset_Handler,
                                                                                   Fault_Handler,
                                                                                   Fault_Handler,
                                                                                   Fault_Handler,
                                                                                   Fault_Handler,
                                                                                   Fault_Handler,
                                                                                   0,
                                                                                   0,
                                                                                   0,
                                                                                   0,
                                                                                   Fault_Handler,
                                                                                   Fault_Handler,
                                                                                   0,
                                                                                   Fault_Handler,
                                                                                   Fault_Handler};
