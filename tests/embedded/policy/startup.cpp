// Cortex-M4 startup for the embedded check (mps2-an386 under QEMU): the vector table, and a reset handler that
// copies .data, zeroes .bss, runs the static constructors (.preinit_array, .init_array) and calls main. Faults
// stop the program with status 100 + the fault number through semihosting.
#include <stdint.h>

extern "C" {
extern uint32_t __data_load__, __data_start__, __data_end__, __bss_start__, __bss_end__, __stack_top__;
extern void (*__preinit_array_start[])(), (*__preinit_array_end[])(), (*__init_array_start[])(),
    (*__init_array_end[])();
int main();
void Reset_Handler();
void Fault_Handler();
}

namespace {
[[noreturn]] void stop(int code) {
  const uint32_t block[2] = {0x20026u, static_cast<uint32_t>(code)};
  register int r0 asm("r0") = 0x20;
  register const void* r1 asm("r1") = block;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  for (;;) {
  }
}
}  // namespace

extern "C" void Reset_Handler() {
  uint32_t* source = &__data_load__;
  for (uint32_t* target = &__data_start__; target < &__data_end__;) *target++ = *source++;
  for (uint32_t* target = &__bss_start__; target < &__bss_end__;) *target++ = 0;
  for (auto** f = __preinit_array_start; f < __preinit_array_end; ++f) (*f)();
  for (auto** f = __init_array_start; f < __init_array_end; ++f) (*f)();
  stop(main());
}

extern "C" void Fault_Handler() {
  uint32_t active;
  asm volatile("mrs %0, ipsr" : "=r"(active));
  stop(100 + static_cast<int>(active & 0x1FF));
}

__attribute__((section(".vectors"), used)) void (*const kVectors[16])() = {
    reinterpret_cast<void (*)()>(&__stack_top__), Reset_Handler, Fault_Handler, Fault_Handler, Fault_Handler,
    Fault_Handler, Fault_Handler, nullptr, nullptr, nullptr, nullptr, Fault_Handler, Fault_Handler, nullptr,
    Fault_Handler, Fault_Handler};
