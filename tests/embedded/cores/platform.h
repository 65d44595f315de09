/* What model_check.c needs from a core (platform_arm.c, platform_riscv.c, platform_host.c). */
#ifndef IMIN_CHECK_PLATFORM_H
#define IMIN_CHECK_PLATFORM_H
#include <stdint.h>

/* Writes a NUL-terminated text (semihosting on a target, stdout on the host). */
void platform_put(const char* text);

/* A free-running counter and the instructions a difference of it stands for (under `qemu -icount shift=0`, one
   instruction a nanosecond: SysTick at 25 MHz on mps2-an386 counts 40 a tick, nRF51's TIMER0 at 16 MHz 62.5, RISC-V's
   minstret 1); 0 on the host. */
uint32_t platform_counter(void);
uint32_t platform_instructions(uint32_t counted);

/* The deepest the stack has been, in bytes (from the pattern the startup paints below the stack's top). */
uint32_t platform_stack_used(void);

#endif
