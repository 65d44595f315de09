// The embedded check's program: runs the exported fixed-point policy (policy.h, made by `imin export`) on a fixed
// input and 1,000 pseudo-random inputs over the observation range, and prints every output and an FNV-1a hash of
// them. Built for the host and for the Cortex-M4; the two outputs must be identical. No heap, no stdio on the
// target: text goes out through semihosting.
#include <stdint.h>

#include "policy.h"

#if defined(__arm__)
namespace {
// Semihosting (ARM DUI 0471): r0 = operation, r1 = argument, `bkpt 0xAB` on M-profile.
int semihost(int operation, const void* argument) {
  register int r0 asm("r0") = operation;
  register const void* r1 asm("r1") = argument;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}
void put(const char* text) { semihost(0x04, text); }  // SYS_WRITE0
[[noreturn]] void stop(int code) {
  const uint32_t block[2] = {0x20026u, static_cast<uint32_t>(code)};  // ADP_Stopped_ApplicationExit
  semihost(0x20, block);                                              // SYS_EXIT_EXTENDED
  for (;;) {
  }
}
}  // namespace
#else
#include <cstdio>
#include <cstdlib>
namespace {
void put(const char* text) { std::fputs(text, stdout); }
[[noreturn]] void stop(int code) { std::exit(code); }
}  // namespace
#endif

namespace {

char line[96];

// Appends the decimal form of `value` at `at`; returns the new end.
char* append_int(char* at, int32_t value) {
  char digits[12];
  int n = 0;
  uint32_t magnitude = value < 0 ? 0u - static_cast<uint32_t>(value) : static_cast<uint32_t>(value);
  do {
    digits[n++] = static_cast<char>('0' + magnitude % 10);
    magnitude /= 10;
  } while (magnitude != 0);
  if (value < 0) *at++ = '-';
  while (n > 0) *at++ = digits[--n];
  return at;
}

char* append_text(char* at, const char* text) {
  while (*text != '\0') *at++ = *text++;
  return at;
}

[[maybe_unused]] char* append_hex(char* at, uint32_t value) {
  for (int shift = 28; shift >= 0; shift -= 4) *at++ = "0123456789abcdef"[(value >> shift) & 0xF];
  return at;
}

uint32_t xorshift(uint32_t& state) {
  state ^= state << 13;
  state ^= state >> 17;
  state ^= state << 5;
  return state;
}

}  // namespace

#if defined(__arm__) && defined(IMIN_COUNT_INSTRUCTIONS)
// Instruction count per inference: SysTick runs at the 25 MHz core clock of mps2-an386; under
// `qemu-system-arm -icount shift=0` each instruction takes 1 ns, so one tick is 40 instructions.
int main() {
  volatile uint32_t* const csr = reinterpret_cast<volatile uint32_t*>(0xE000E010u);
  volatile uint32_t* const rvr = reinterpret_cast<volatile uint32_t*>(0xE000E014u);
  volatile uint32_t* const cvr = reinterpret_cast<volatile uint32_t*>(0xE000E018u);
  int16_t in[IMIN_POLICY_INPUTS];
  int16_t out[IMIN_POLICY_OUTPUTS];
  uint32_t state = 2463534242u;
  for (int i = 0; i < IMIN_POLICY_INPUTS; ++i) in[i] = static_cast<int16_t>(static_cast<int32_t>(xorshift(state) % 12288u) - 6144);
  constexpr int kRuns[2] = {0, 1000};
  uint32_t ticks[2];
  int32_t sink = 0;
  for (int r = 0; r < 2; ++r) {
    *rvr = 0xFFFFFFu;
    *cvr = 0;
    *csr = 5u;  // enable, processor clock, no interrupt
    const uint32_t start = *cvr;
    for (int k = 0; k < kRuns[r]; ++k) {
      in[k % IMIN_POLICY_INPUTS] = static_cast<int16_t>(in[k % IMIN_POLICY_INPUTS] ^ 1);
      imin_policy_infer(in, out);
      sink += out[0];
    }
    ticks[r] = (start - *cvr) & 0xFFFFFFu;  // 24-bit down-counter; it reloads from 0 at the first tick
    *csr = 0;
  }
  char* at = append_text(line, "instructions per inference ");
  at = append_int(at, static_cast<int32_t>((ticks[1] - ticks[0]) * 40u / 1000u));
  at = append_text(at, sink == 12345 ? " \n" : "\n");
  *at = '\0';
  put(line);
  stop(0);
}
#else
int main() {
  uint32_t hash = 2166136261u;
  uint32_t state = 2463534242u;
  int16_t in[IMIN_POLICY_INPUTS];
  int16_t out[IMIN_POLICY_OUTPUTS];
  for (int trial = 0; trial <= 1000; ++trial) {
    for (int i = 0; i < IMIN_POLICY_INPUTS; ++i) {
      // Trial 0: every feature 0.5; then uniform over [-1.5, 1.5) in Q3.12.
      in[i] = trial == 0 ? static_cast<int16_t>(2048)
                         : static_cast<int16_t>(static_cast<int32_t>(xorshift(state) % 12288u) - 6144);
    }
    imin_policy_infer(in, out);
    const int32_t mean = imin_policy_beta_mean_q15(out[0], out[1]);
    char* at = append_int(line, trial);
    at = append_text(at, " ");
    at = append_int(at, out[0]);
    at = append_text(at, " ");
    at = append_int(at, out[1]);
    at = append_text(at, " ");
    at = append_int(at, mean);
    at = append_text(at, "\n");
    *at = '\0';
    put(line);
    const int32_t values[3] = {out[0], out[1], mean};
    for (const int32_t v : values) {
      for (int b = 0; b < 4; ++b) {
        hash ^= static_cast<uint32_t>(v >> (8 * b)) & 0xFFu;
        hash *= 16777619u;
      }
    }
  }
  char* at = append_text(line, "fnv1a ");
  at = append_hex(at, hash);
  at = append_text(at, "\n");
  *at = '\0';
  put(line);
  stop(0);
}
#endif
