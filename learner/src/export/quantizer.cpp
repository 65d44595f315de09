#include "learner/export/quantizer.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "elementary/activations.hpp"
#include "learner/nets/trainable_mlp.hpp"
#include "nn/beta_head.hpp"

namespace learner {
namespace {

constexpr double kQ12 = 4096.0;
constexpr double kQ12Max = 32767.0 / 4096.0;

double lipschitz(nn::Activation kind) { return kind == nn::Activation::sigmoid ? 0.25 : 1.0; }

// Error an activation adds when its Q3.12 pre-activation saturates `excess` beyond the representable range.
double saturation_error(nn::Activation kind, double excess) {
  if (excess <= 0.0) return 0.0;
  switch (kind) {
    case nn::Activation::tanh:
      return 1.0 - elementary::tanh(kQ12Max);
    case nn::Activation::sigmoid:
      return elementary::sigmoid(-kQ12Max);
    case nn::Activation::identity:
    case nn::Activation::relu:
    case nn::Activation::softplus:
      return excess + 1e-3;
  }
  return excess;
}

// nn/'s float32 activation of x, widened.
double activate_float32(nn::Activation kind, double x) { return nn::activate(kind, static_cast<float>(x)); }

}  // namespace

double activation_table_error(nn::Activation kind) {
  double worst = 0.0;
  for (std::int32_t raw = -32768; raw <= 32767; ++raw) {
    const auto x = static_cast<std::int16_t>(raw);
    const double table = nn::activate_q12(kind, x) / kQ12;
    worst = std::max(worst, std::fabs(table - activate_double(kind, raw / kQ12)));
  }
  return worst;
}

kernel::Expected<QuantizedMlp> quantize(const nn::MlpF32& mlp) {
  QuantizedMlp q;
  q.weights.resize(mlp.layer_count);
  q.biases.resize(mlp.layer_count);
  for (std::uint32_t k = 0; k < mlp.layer_count; ++k) {
    const nn::DenseF32& layer = mlp.layers[k];
    const std::size_t count = static_cast<std::size_t>(layer.inputs) * layer.outputs;
    double max_abs = 0.0;
    for (std::size_t i = 0; i < count; ++i)
      max_abs = std::max(max_abs, std::fabs(static_cast<double>(layer.weights[i])));
    for (int frac = 15; frac >= 0; --frac) {
      const double scale = std::ldexp(1.0, frac);
      if (max_abs * scale > 32767.0) continue;
      q.weights[k].assign(count, 0);
      for (std::size_t i = 0; i < count; ++i) {
        q.weights[k][i] = static_cast<std::int16_t>(std::lround(layer.weights[i] * scale));
      }
      q.biases[k].assign(layer.outputs, 0);
      bool fits = true;
      for (std::uint32_t o = 0; o < layer.outputs; ++o) {
        const double b = std::round(layer.bias[o] * scale * kQ12);
        fits = fits && std::fabs(b) < 2147483647.0;
        q.biases[k][o] = fits ? static_cast<std::int32_t>(b) : 0;
      }
      const nn::DenseQ16 candidate{
          layer.inputs,    layer.outputs, q.weights[k].data(), q.biases[k].data(), static_cast<std::uint8_t>(frac),
          layer.activation};
      if (fits && nn::worst_case_accumulator(candidate) < (std::int64_t{1} << 31)) {
        q.layers.push_back(candidate);
        break;
      }
    }
    if (q.layers.size() != k + 1) {
      return kernel::Error{"layer " + std::to_string(k) +
                           ": cannot be represented in int16 without int32 accumulator overflow (largest |weight| " +
                           std::to_string(max_abs) + ")"};
    }
  }
  return q;
}

QuantizationReport report_quantization(const nn::MlpF32& mlp, const QuantizedMlp& fixed,
                                       const std::vector<float>& inputs) {
  QuantizationReport report;
  const std::uint32_t width = mlp.layers[0].inputs;
  const std::size_t rows = inputs.size() / width;
  // The input box.
  std::vector<double> lo(width, HUGE_VAL), hi(width, -HUGE_VAL);
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::uint32_t i = 0; i < width; ++i) {
      lo[i] = std::min(lo[i], static_cast<double>(inputs[r * width + i]));
      hi[i] = std::max(hi[i], static_cast<double>(inputs[r * width + i]));
    }
  }
  // Per-neuron error bounds, propagated with interval bounds of the float network. The tables' errors are
  // measured from nn/'s own tables, so a changed table changes the bound.
  const double table_error[5] = {0.0, 0.0, activation_table_error(nn::Activation::tanh),
                                 activation_table_error(nn::Activation::sigmoid),
                                 activation_table_error(nn::Activation::softplus)};
  std::vector<double> error(width);
  for (std::uint32_t i = 0; i < width; ++i) {
    const double excess = std::max(std::fabs(lo[i]), std::fabs(hi[i])) - kQ12Max;
    error[i] = 0.5 / kQ12 + std::max(0.0, excess);
  }
  for (std::uint32_t k = 0; k < mlp.layer_count; ++k) {
    const nn::DenseF32& layer = mlp.layers[k];
    const nn::DenseQ16& q = fixed.layers[k];
    LayerQuantization info;
    info.weight_frac_bits = q.weight_frac_bits;
    info.worst_accumulator = nn::worst_case_accumulator(q);
    const double scale = std::ldexp(1.0, q.weight_frac_bits);
    std::vector<double> next_lo(layer.outputs), next_hi(layer.outputs), next_error(layer.outputs);
    for (std::uint32_t o = 0; o < layer.outputs; ++o) {
      double z_lo = layer.bias[o], z_hi = layer.bias[o], bound = 0.0;
      for (std::uint32_t i = 0; i < layer.inputs; ++i) {
        const double w = layer.weights[o * layer.inputs + i];
        const double wq = q.weights[o * layer.inputs + i] / scale;
        info.max_abs_weight = std::max(info.max_abs_weight, std::fabs(w));
        info.max_weight_rounding = std::max(info.max_weight_rounding, std::fabs(w - wq));
        z_lo += std::min(w * lo[i], w * hi[i]);
        z_hi += std::max(w * lo[i], w * hi[i]);
        bound += std::fabs(wq) * error[i] + std::fabs(w - wq) * std::max(std::fabs(lo[i]), std::fabs(hi[i]));
      }
      bound += std::fabs(layer.bias[o] - q.bias[o] / (scale * kQ12)) + 0.5 / kQ12;  // bias and output rounding
      // The float network's own rounding: a float32 sum of n + 1 terms is within gamma_(n+1) of the exact sum
      // of their magnitudes, and its activation within a few ulps.
      const double n = layer.inputs + 1.0, u = std::ldexp(1.0, -24);
      double magnitude = std::fabs(layer.bias[o]);
      for (std::uint32_t i = 0; i < layer.inputs; ++i) {
        magnitude += std::fabs(layer.weights[o * layer.inputs + i]) * std::max(std::fabs(lo[i]), std::fabs(hi[i]));
      }
      bound += n * u / (1.0 - n * u) * magnitude;
      info.pre_activation_bound = std::max({info.pre_activation_bound, std::fabs(z_lo), std::fabs(z_hi)});
      const double excess = std::max(std::fabs(z_lo), std::fabs(z_hi)) + bound - kQ12Max;
      next_error[o] = lipschitz(layer.activation) * bound + table_error[static_cast<int>(layer.activation)] +
                      saturation_error(layer.activation, excess) +
                      4.0 * u * std::max(1.0, std::fabs(z_lo) + std::fabs(z_hi));
      const double a = activate_float32(layer.activation, z_lo);
      const double b = activate_float32(layer.activation, z_hi);
      // Every activation here is monotone, so the interval maps end to end.
      next_lo[o] = std::min(a, b);
      next_hi[o] = std::max(a, b);
    }
    report.layers.push_back(info);
    lo = next_lo;
    hi = next_hi;
    error = next_error;
  }
  // The Beta mean: alpha = 1 + softplus(z0) moves at most as much as z0 (plus its table error and saturation),
  // and the mean moves by at most a quarter of each parameter's change (alpha, beta >= 1); Q1.15 truncation.
  double action_bound = 1.0 / 32768.0 + 1e-5;
  for (int o = 0; o < 2; ++o) {
    const double excess = std::max(std::fabs(lo[o]), std::fabs(hi[o])) + error[o] - kQ12Max;
    action_bound += 0.25 * (error[o] + table_error[4] + std::max(0.0, excess) + (excess > 0.0 ? 1e-3 : 0.0));
  }
  report.action_error_bound = action_bound;
  // Measured errors over the inputs themselves.
  const nn::MlpF32 f = mlp;
  const nn::MlpQ16 qm = fixed.mlp();
  std::vector<float> scratch(nn::scratch_elements(f, 1));
  std::vector<std::int16_t> scratch_q(nn::scratch_elements(qm, 1));
  std::vector<std::int16_t> in_q(width);
  double output_sum = 0.0, action_sum = 0.0;
  for (std::size_t r = 0; r < rows; ++r) {
    float out[2];
    std::int16_t out_q[2];
    nn::forward(f, inputs.data() + r * width, 1, out, scratch.data());
    for (std::uint32_t i = 0; i < width; ++i) in_q[i] = nn::to_q12(inputs[r * width + i]);
    nn::forward(qm, in_q.data(), 1, out_q, scratch_q.data());
    for (int o = 0; o < 2; ++o) {
      const double e = std::fabs(out_q[o] / kQ12 - out[o]);
      report.worst_output_error = std::max(report.worst_output_error, e);
      output_sum += e;
    }
    const double a = nn::beta_head(out[0], out[1]).mean;
    const double aq = nn::beta_mean_q15(out_q[0], out_q[1]) / 32768.0;
    report.worst_action_error = std::max(report.worst_action_error, std::fabs(a - aq));
    action_sum += std::fabs(a - aq);
  }
  report.mean_output_error = rows == 0 ? 0.0 : output_sum / (2.0 * static_cast<double>(rows));
  report.mean_action_error = rows == 0 ? 0.0 : action_sum / static_cast<double>(rows);
  return report;
}

}  // namespace learner
