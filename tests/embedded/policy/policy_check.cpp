// The embedded check's program. One int16 policy, carried twice: as the exported C header (policy.h, `imin
// export --format c-header`, with SMLAD on a DSP core) and as its .imn file (policy_model.h), read and run by the
// nn/ library itself (nn::read_model, nn::forward, nn::beta_mean_q15). On a fixed input, on real observations
// recorded from a simulation (policy_observations.h) and on 1,000 pseudo-random inputs over [-1.5, 1.5) it runs
// both, prints the header's outputs, marks any input where nn/ differs, and ends with the count of such inputs
// and an FNV-1a hash of every output of both. Built for the host and for the Cortex-M4; the check requires zero
// differences on each and the two texts identical. No heap, no stdio on the target: text goes out through
// semihosting.
#include <stdint.h>

#include "hal/text_writer.hpp"
#include "nn/beta_head.hpp"
#include "nn/mlp.hpp"
#include "nn/model_file.hpp"
#include "policy.h"
#include "policy_model.h"
#include "policy_observations.h"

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

char line[192];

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
  for (int i = 0; i < IMIN_POLICY_INPUTS; ++i)
    in[i] = static_cast<int16_t>(static_cast<int32_t>(xorshift(state) % 12288u) - 6144);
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
  hal::TextWriter(line, sizeof line)
      .text("instructions per inference ")
      .decimal((ticks[1] - ticks[0]) * 40u / 1000u)
      .text(sink == 12345 ? " \n" : "\n");
  put(line);
  stop(0);
}
#else
namespace {

uint32_t hash = 2166136261u;

void absorb(int32_t v) {
  for (int b = 0; b < 4; ++b) {
    hash ^= static_cast<uint32_t>(v >> (8 * b)) & 0xFFu;
    hash *= 16777619u;
  }
}

alignas(4) uint8_t storage[8192];
int16_t scratch[256];

}  // namespace

int main() {
  // nn/'s own reader and forward pass over the same quantized model the header was exported from.
  nn::Model model;
  nn::ModelError error;
  const size_t need = nn::model_storage_bytes(imin_policy_model, imin_policy_model_BYTES);
  if (need == 0 || need > sizeof storage ||
      !nn::read_model(imin_policy_model, imin_policy_model_BYTES, storage, sizeof storage, &model, &error) ||
      model.format != nn::NumberFormat::q16 || nn::scratch_elements(model.mlp_q16(), 1) > 256) {
    hal::TextWriter(line, sizeof line).text("policy_model.h: refused by nn::read_model: ").text(error.message);
    put(line);
    put("\n");
    stop(1);
  }
  const nn::MlpQ16 mlp = model.mlp_q16();
  uint32_t state = 2463534242u;
  int16_t in[IMIN_POLICY_INPUTS];
  int16_t out[IMIN_POLICY_OUTPUTS];
  int16_t out_nn[IMIN_POLICY_OUTPUTS];
  int32_t differing = 0;
  const int real = IMIN_REAL_OBSERVATIONS;
  for (int trial = 0; trial <= real + 1000; ++trial) {
    for (int i = 0; i < IMIN_POLICY_INPUTS; ++i) {
      // Trial 0: every feature 0.5; then the real observations; then uniform over [-1.5, 1.5) in Q3.12.
      in[i] = trial == 0      ? static_cast<int16_t>(2048)
              : trial <= real ? imin_real_observations[(trial - 1) * IMIN_POLICY_INPUTS + i]
                              : static_cast<int16_t>(static_cast<int32_t>(xorshift(state) % 12288u) - 6144);
    }
    imin_policy_infer(in, out);
    const int32_t mean = imin_policy_beta_mean_q15(out[0], out[1], IMIN_POLICY_OUTPUT_FRAC_BITS);
    nn::forward(mlp, in, 1, out_nn, scratch);
    const int32_t mean_nn = nn::beta_mean_q15(out_nn[0], out_nn[1], mlp.output_frac_bits());
    const bool same = out_nn[0] == out[0] && out_nn[1] == out[1] && mean_nn == mean;
    hal::TextWriter text(line, sizeof line);
    text.decimal(trial).text(" ").decimal(out[0]).text(" ").decimal(out[1]).text(" ").decimal(mean);
    if (!same) {
      ++differing;
      text.text(" nn/ differs: ").decimal(out_nn[0]).text(" ").decimal(out_nn[1]).text(" ").decimal(mean_nn);
    }
    text.text("\n");
    put(line);
    const int32_t values[6] = {out[0], out[1], mean, out_nn[0], out_nn[1], mean_nn};
    for (const int32_t v : values) absorb(v);
  }
  hal::TextWriter(line, sizeof line)
      .text("inputs where nn/ and the header differ: ")
      .decimal(differing)
      .text("\nfnv1a ")
      .hex(hash, 8)
      .text("\n");
  put(line);
  stop(0);
}
#endif
