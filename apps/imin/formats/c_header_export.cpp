#include "formats/c_header_export.hpp"

#include <charconv>
#include <set>
#include <vector>

#include "c_export_kernels.hpp"
#include "nn/activation.hpp"

namespace imin_app {
namespace {

std::string float_literal(float value) {
  char text[40];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;
  std::string s(text, end);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s + "f";
}

template <class T, class F>
void array(std::string& out, const char* type, const std::string& name, const T* values, std::size_t count,
           F&& format) {
  out += "static const " + std::string(type) + " " + name + "[" + std::to_string(count) + "] = {";
  for (std::size_t i = 0; i < count; ++i) {
    if (i % 12 == 0) out += "\n    ";
    out += format(values[i]);
    out += i + 1 < count ? ", " : "";
  }
  out += "\n};\n";
}

// The parts of a kernel file of nn/c_export/ around its infer marker, with "imin_policy" replaced by `prefix`.
enum class Part { before_infer, after_infer };
std::string kernel_part(const std::string& kernel, const std::string& prefix, Part part) {
  const std::string begin = "/* imin-export: begin */\n", infer = "/* imin-export: infer */\n",
                    end = "/* imin-export: end */\n";
  const std::size_t b = kernel.find(begin) + begin.size(), i = kernel.find(infer), e = kernel.find(end);
  std::string text =
      part == Part::before_infer ? kernel.substr(b, i - b) : kernel.substr(i + infer.size(), e - i - infer.size());
  for (std::size_t at = text.find("imin_policy"); at != std::string::npos;
       at = text.find("imin_policy", at + prefix.size())) {
    text.replace(at, 11, prefix);
  }
  return text;
}

std::string int32_literal(std::int32_t v) {
  return v == INT32_MIN ? std::string("(-2147483647 - 1)") : std::to_string(v);
}

// nn/'s tables t of `tables`, as the interpolation uses them: tanh's and sigmoid's 513 Q16 knots as base[k] = 128 t[k]
// + 256 and step[k] = t[k + 1] - t[k] (a Q3.12 input to Q1.14), softplus's 257 Q3.12 knots as base[k] = 256 t[k] +
// 128 and the same steps (the rounding half included), so that one multiply-accumulate and one shift interpolate;
// then the int16 kernel (nn/c_export/imin_policy_q16.c) with the network's infer function.
void append_q16_code(std::string& out, const nn::Model& model, const std::string& p,
                     const std::set<nn::Activation>& tables, std::uint32_t widest) {
  for (const nn::Activation kind : tables) {
    std::vector<std::int32_t> base;
    std::vector<std::int16_t> step;
    if (const std::int32_t* t = nn::activation_table_q16(kind)) {
      for (int k = 0; k < 512; ++k) {
        base.push_back(128 * t[k] + 256);
        step.push_back(static_cast<std::int16_t>(t[k + 1] - t[k]));
      }
    } else {
      const std::int16_t* q12 = nn::softplus_table_q12();
      for (int k = 0; k < 256; ++k) {
        base.push_back(256 * std::int32_t{q12[k]} + 128);
        step.push_back(static_cast<std::int16_t>(q12[k + 1] - q12[k]));
      }
    }
    array(out, "int32_t", p + "_base_" + nn::activation_name(kind), base.data(), base.size(), int32_literal);
    array(out, "int16_t", p + "_step_" + nn::activation_name(kind), step.data(), step.size(),
          [](std::int16_t v) { return std::to_string(v); });
  }
  out += '\n';
  out += kernel_part(kPolicyKernelQ16, p, Part::before_infer);
  out +=
      "/* Inputs with <PREFIX>_INPUT_FRAC_BITS fractional bits to outputs with <PREFIX>_OUTPUT_FRAC_BITS, bit for bit "
      "as imin's nn/\n   computes them. */\n";
  // The layers' buffers are unions with an int32_t, so that they are 4-byte aligned for the Cortex-M4's LDRD; the
  // input is copied into one (its caller's array may have any alignment), padded to an even count.
  const std::uint32_t inputs = model.q16[0].inputs;
  out += "static inline void " + p + "_infer(const int16_t* in, int16_t* out) {\n";
  out += "  union { int32_t align; int16_t v[" + std::to_string(widest + 1) + "]; } a, b;\n";
  out += "  union { int32_t align; int16_t v[" + std::to_string(inputs + 1) + "]; } x;\n";
  out += "  memcpy(x.v, in, sizeof(int16_t) * " + std::to_string(inputs) + ");\n";
  out += "  (void)a;\n  (void)b;\n";
  const std::uint32_t n = model.layer_count;
  for (std::uint32_t k = 0; k < n; ++k) {
    const nn::DenseQ16& l = model.q16[k];
    const std::string src = k == 0 ? "x.v" : (k % 2 == 1 ? "a.v" : "b.v");
    const std::string dst = k + 1 == n ? "out" : (k % 2 == 0 ? "a.v" : "b.v");
    const bool has_table =
        nn::activation_table_q16(l.activation) != nullptr || l.activation == nn::Activation::softplus;
    const int kind = l.activation == nn::Activation::relu       ? 1
                     : l.activation == nn::Activation::softplus ? 4
                     : has_table                                ? 2
                                                                : 0;
    const std::string k_ = std::to_string(k);
    out += "  " + p + "_dense(" + p + "_w" + k_ + ", " + p + "_b" + k_ + ", " + p + "_m" + k_ + ", " +
           std::to_string(l.shift) + ", " + std::to_string(l.inputs) + ", " + std::to_string(l.outputs) + ", " +
           std::to_string(kind) + ", " +
           (has_table ? p + "_base_" + nn::activation_name(l.activation) + ", " + p + "_step_" +
                            nn::activation_name(l.activation)
                      : std::string("0, 0")) +
           ", " + std::to_string(l.output_frac_bits) + ", " + src + ", " + dst + ");\n";
  }
  out += "}\n\n";
  out += kernel_part(kPolicyKernelQ16, p, Part::after_infer);
}

// The float32 kernel (nn/c_export/imin_policy_f32.c: nn::tanh_f32 operation for operation, and the layers) with
// the network's infer function.
void append_f32_code(std::string& out, const nn::Model& model, const std::string& p, std::uint32_t widest) {
  out += '\n';
  out += kernel_part(kPolicyKernelF32, p, Part::before_infer);
  out += "static inline void " + p + "_infer(const float* in, float* out) {\n";
  out += "  float a[" + std::to_string(widest) + "], b[" + std::to_string(widest) + "];\n";
  out += "  (void)a;\n  (void)b;\n";
  const std::uint32_t n = model.layer_count;
  for (std::uint32_t k = 0; k < n; ++k) {
    const nn::DenseF32& l = model.f32[k];
    const std::string src = k == 0 ? "in" : (k % 2 == 1 ? "a" : "b");
    const std::string dst = k + 1 == n ? "out" : (k % 2 == 0 ? "a" : "b");
    out += "  " + p + "_dense(" + p + "_w" + std::to_string(k) + ", " + p + "_b" + std::to_string(k) + ", " +
           std::to_string(l.inputs) + ", " + std::to_string(l.outputs) + ", " +
           std::to_string(static_cast<int>(l.activation)) + ", " + src + ", " + dst + ");\n";
  }
  out += "}\n";
}

}  // namespace

std::string c_header(const nn::Model& model, const std::string& p) {
  const bool fixed = model.format == nn::NumberFormat::q16;
  const std::uint32_t n = model.layer_count;
  const std::uint32_t inputs = fixed ? model.q16[0].inputs : model.f32[0].inputs;
  const std::uint32_t outputs = fixed ? model.q16[n - 1].outputs : model.f32[n - 1].outputs;
  std::uint32_t widest = 1;
  for (std::uint32_t k = 0; k + 1 < n; ++k) {
    const std::uint32_t w = fixed ? model.q16[k].outputs : model.f32[k].outputs;
    if (w > widest) widest = w;
  }
  std::string guard = p;
  for (char& c : guard) c = static_cast<char>(c >= 'a' && c <= 'z' ? c - 32 : c);
  std::string out;
  out +=
      "/* Generated by `imin export`; do not edit. A " + std::to_string(n) + "-layer MLP, " + std::to_string(inputs) +
      " inputs, " + std::to_string(outputs) + " outputs, " +
      (fixed ? "int16 fixed point (per-layer formats, int32 accumulators, requantisation by multiply and shift, round "
               "half up, saturation)"
             : "float32") +
      ".\n   No heap, no exceptions, no RTTI; C99 or C++. Right shifts of negative values are arithmetic, as GCC and\n"
      "   Clang do on every target (and C++20 requires). */\n";
  out += "#ifndef " + guard + "_H\n#define " + guard + "_H\n\n#include <stdint.h>\n";
  if (fixed) {
    out +=
        "#if defined(__ARM_FEATURE_DSP) || defined(__ARM_FEATURE_SAT)\n#include <arm_acle.h>\n#endif\n"
        "#include <string.h>\n";
  }
  if (!fixed) out += "#include <string.h>\n";  // no <math.h>: the float kernel calls no libm function
  out += "\n#define " + guard + "_INPUTS " + std::to_string(inputs) + "\n#define " + guard + "_OUTPUTS " +
         std::to_string(outputs) + "\n#define " + guard + "_OUTPUT_SCALE " + float_literal(model.output_scale) + "\n";
  if (fixed) {
    out += "#define " + guard + "_INPUT_FRAC_BITS " + std::to_string(model.q16[0].input_frac_bits) + "\n#define " +
           guard + "_OUTPUT_FRAC_BITS " + std::to_string(model.q16[n - 1].output_frac_bits) + "\n";
  }
  out += "\n";
  std::set<nn::Activation> tables;
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::string index = std::to_string(k);
    if (fixed) {
      const nn::DenseQ16& l = model.q16[k];
      // Two weights a word (w[2j] low, w[2j + 1] high), each row padded to an even count with a zero weight.
      const std::uint32_t pairs = (l.inputs + 1) / 2;
      std::vector<std::int32_t> packed;
      for (std::uint32_t o = 0; o < l.outputs; ++o) {
        const std::int16_t* row = l.weights + static_cast<std::size_t>(o) * l.inputs;
        for (std::uint32_t j = 0; j < pairs; ++j) {
          const auto low = static_cast<std::uint16_t>(row[2 * j]);
          const auto high = static_cast<std::uint16_t>(2 * j + 1 < l.inputs ? row[2 * j + 1] : 0);
          packed.push_back(static_cast<std::int32_t>(static_cast<std::uint32_t>(low) | (std::uint32_t{high} << 16)));
        }
      }
      array(out, "int32_t", p + "_w" + index, packed.data(), packed.size(), int32_literal);
      array(out, "int32_t", p + "_b" + index, l.bias, l.outputs, int32_literal);
      array(out, "int32_t", p + "_m" + index, l.multiplier, l.outputs, int32_literal);
      if (nn::activation_table_q16(l.activation) != nullptr || l.activation == nn::Activation::softplus) {
        tables.insert(l.activation);
      }
    } else {
      const nn::DenseF32& l = model.f32[k];
      array(out, "float", p + "_w" + index, l.weights, static_cast<std::size_t>(l.inputs) * l.outputs, float_literal);
      array(out, "float", p + "_b" + index, l.bias, l.outputs, float_literal);
    }
  }
  if (fixed) {
    tables.insert(nn::Activation::softplus);  // the Beta head
    append_q16_code(out, model, p, tables, widest);
  } else {
    append_f32_code(out, model, p, widest);
  }
  out += "\n#endif /* " + guard + "_H */\n";
  return out;
}

}  // namespace imin_app
