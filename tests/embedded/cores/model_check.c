/* The per-core check's program, C99: one exported model header (model.h, prefix imin_model; int16, or float32 with
   IMIN_CHECK_FLOAT) runs on every row of check_inputs.h (make_check_inputs.cpp), and prints the FNV-1a of its outputs
   (and of the Beta mean for a policy) beside nn/'s on the host, then the instructions one inference takes and the
   stack it used. The same source runs on the host and, under QEMU, on each core (platform.h: text out, stop, an
   instruction counter, the stack's extent). No heap, no stdio. */
#include <stdint.h>
#include <string.h>

#include "check_inputs.h"
#include "model.h"
#include "platform.h"

static uint32_t hash = 2166136261u;

static void absorb(uint32_t v) {
  for (int b = 0; b < 4; ++b) {
    hash ^= (v >> (8 * b)) & 0xFFu;
    hash *= 16777619u;
  }
}

static char line[128];

/* Appends `text` at `p`. */
static char* text(char* p, const char* s) {
  while (*s != '\0') *p++ = *s++;
  *p = '\0';
  return p;
}

/* Appends v in decimal, or as eight hex digits. */
static char* decimal(char* p, uint32_t v) {
  char digits[12];
  int n = 0;
  do {
    digits[n++] = (char)('0' + v % 10u);
    v /= 10u;
  } while (v != 0u);
  while (n > 0) *p++ = digits[--n];
  *p = '\0';
  return p;
}
static char* hex8(char* p, uint32_t v) {
  for (int k = 7; k >= 0; --k) *p++ = "0123456789abcdef"[(v >> (4 * k)) & 0xFu];
  *p = '\0';
  return p;
}

#if defined(IMIN_CHECK_FLOAT)
typedef float value_t;
static void load(value_t* in, int row) {
  for (int i = 0; i < IMIN_MODEL_INPUTS; ++i) memcpy(&in[i], &imin_check_rows[row * IMIN_MODEL_INPUTS + i], 4);
}
static uint32_t bits(value_t v) {
  uint32_t b;
  memcpy(&b, &v, 4);
  return b;
}
#else
typedef int16_t value_t;
static void load(value_t* in, int row) {
  for (int i = 0; i < IMIN_MODEL_INPUTS; ++i) in[i] = imin_check_rows[row * IMIN_MODEL_INPUTS + i];
}
static uint32_t bits(value_t v) { return (uint32_t)(int32_t)v; }
#endif

static value_t in[IMIN_MODEL_INPUTS];
static value_t out[IMIN_MODEL_OUTPUTS];
static volatile uint32_t sink;

int main(void) {
  for (int r = 0; r < IMIN_CHECK_ROWS; ++r) {
    load(in, r);
    imin_model_infer(in, out);
    for (int o = 0; o < IMIN_MODEL_OUTPUTS; ++o) absorb(bits(out[o]));
#if IMIN_CHECK_BETA && !defined(IMIN_CHECK_FLOAT)
    absorb((uint32_t)imin_model_beta_mean_q15(out[0], out[1], IMIN_MODEL_OUTPUT_FRAC_BITS));
#endif
  }
  char* p = text(line, "fnv1a ");
  p = hex8(p, hash);
  p = text(p, " rows ");
  p = decimal(p, IMIN_CHECK_ROWS);
  p = text(p, " nn/ on the host ");
  p = text(p, IMIN_CHECK_REFERENCE);
  text(p, "\n");
  platform_put(line);
  /* Instructions per inference: 100 inferences against 100 rounds of the same loop without the inference. */
  uint32_t spent[2];
  for (int pass = 0; pass < 2; ++pass) {
    load(in, 0);
    const uint32_t start = platform_counter();
    for (int k = 0; k < 100; ++k) {
      in[k % IMIN_MODEL_INPUTS] = (value_t)(in[k % IMIN_MODEL_INPUTS] + (value_t)1);
      if (pass == 1) imin_model_infer(in, out);
      sink = bits(out[0]);
    }
    spent[pass] = platform_counter() - start;
  }
  p = text(line, "instructions per inference ");
  p = decimal(p, platform_instructions(spent[1] - spent[0]) / 100u);
  p = text(p, "\nstack bytes ");
  p = decimal(p, platform_stack_used());
  text(p, "\n");
  platform_put(line);
  return 0;
}
