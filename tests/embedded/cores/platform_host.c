/* model_check.c on the host: stdout, no counter, no stack measure. */
#include <stdio.h>

#include "platform.h"

void platform_put(const char* text) { fputs(text, stdout); }
uint32_t platform_counter(void) { return 0u; }
uint32_t platform_instructions(uint32_t counted) { return counted; }
uint32_t platform_stack_used(void) { return 0u; }
