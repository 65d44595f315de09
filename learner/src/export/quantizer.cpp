#include "learner/export/quantizer.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "elementary/activations.hpp"
#include "learner/nets/trainable_mlp.hpp"
#include "nn/beta_head.hpp"

namespace learner {
namespace {

constexpr double kInt16Max = 32767.0;
// A layer's format holds its pre-activations' reach over the box points and calibration rows times this, unless the
// interval bound over the box is smaller. Measured on the 118 interpolators of a full experiment: 2 costs a bit
// where it matters (the worst LA interpolator's error 1.37e-2 of its range against 7.4e-3 at 1.25).
constexpr double kReachMargin = 1.25;

double lipschitz(nn::Activation kind) { return kind == nn::Activation::sigmoid ? 0.25 : 1.0; }

// The largest real value of format Q(15-f).f.
double format_max(int frac_bits) { return kInt16Max / std::ldexp(1.0, frac_bits); }

// The finest format (at most `finest` fractional bits) whose range holds `range`; -1 when none does.
int frac_bits_for(double range, int finest) {
  for (int f = finest; f >= 0; --f) {
    if (range * std::ldexp(1.0, f) + 0.5 <= kInt16Max) return f;
  }
  return -1;
}

// Error an activation adds when its pre-activation saturates `excess` beyond its format's range.
double saturation_error(nn::Activation kind, double excess, int frac_bits) {
  if (excess <= 0.0) return 0.0;
  switch (kind) {
    case nn::Activation::tanh:
      return 1.0 - elementary::tanh(format_max(frac_bits));
    case nn::Activation::sigmoid:
      return elementary::sigmoid(-format_max(frac_bits));
    case nn::Activation::identity:
    case nn::Activation::relu:
    case nn::Activation::softplus:
      return excess + 1e-3;
  }
  return excess;
}

// nn/'s float32 activation of x, widened.
double activate_float32(nn::Activation kind, double x) { return nn::activate(kind, static_cast<float>(x)); }

// The box the rows of `points` span, per input.
void box_of(const std::vector<float>& points, std::uint32_t width, std::vector<double>& lo, std::vector<double>& hi) {
  lo.assign(width, HUGE_VAL);
  hi.assign(width, -HUGE_VAL);
  for (std::size_t r = 0; r < points.size() / width; ++r) {
    for (std::uint32_t i = 0; i < width; ++i) {
      lo[i] = std::min(lo[i], static_cast<double>(points[r * width + i]));
      hi[i] = std::max(hi[i], static_cast<double>(points[r * width + i]));
    }
  }
}

// Per layer, the largest |pre-activation| over a box by interval bounds of the float network.
std::vector<double> interval_ranges(const nn::MlpF32& mlp, std::vector<double> lo, std::vector<double> hi) {
  std::vector<double> ranges;
  for (std::uint32_t k = 0; k < mlp.layer_count; ++k) {
    const nn::DenseF32& layer = mlp.layers[k];
    std::vector<double> next_lo(layer.outputs), next_hi(layer.outputs);
    double range = 0.0;
    for (std::uint32_t o = 0; o < layer.outputs; ++o) {
      double z_lo = layer.bias[o], z_hi = layer.bias[o];
      for (std::uint32_t i = 0; i < layer.inputs; ++i) {
        const double w = layer.weights[o * layer.inputs + i];
        z_lo += std::min(w * lo[i], w * hi[i]);
        z_hi += std::max(w * lo[i], w * hi[i]);
      }
      range = std::max({range, std::fabs(z_lo), std::fabs(z_hi)});
      const double a = activate_float32(layer.activation, z_lo), b = activate_float32(layer.activation, z_hi);
      next_lo[o] = std::min(a, b);
      next_hi[o] = std::max(a, b);
    }
    ranges.push_back(range);
    lo = next_lo;
    hi = next_hi;
  }
  return ranges;
}

// Per layer, the largest |pre-activation| the rows of `points` reach (double precision).
void observed_ranges(const nn::MlpF32& mlp, const std::vector<float>& points, std::vector<double>& ranges) {
  const std::uint32_t width = mlp.layers[0].inputs;
  std::vector<double> x, y;
  for (std::size_t r = 0; r < points.size() / width; ++r) {
    x.assign(points.begin() + static_cast<std::ptrdiff_t>(r * width),
             points.begin() + static_cast<std::ptrdiff_t>((r + 1) * width));
    for (std::uint32_t k = 0; k < mlp.layer_count; ++k) {
      const nn::DenseF32& layer = mlp.layers[k];
      y.assign(layer.outputs, 0.0);
      for (std::uint32_t o = 0; o < layer.outputs; ++o) {
        double z = layer.bias[o];
        for (std::uint32_t i = 0; i < layer.inputs; ++i) z += layer.weights[o * layer.inputs + i] * x[i];
        ranges[k] = std::max(ranges[k], std::fabs(z));
        y[o] = activate_float32(layer.activation, z);
      }
      x = y;
    }
  }
}

}  // namespace

double activation_table_error(nn::Activation kind, int frac_bits) {
  const double in_scale = std::ldexp(1.0, nn::pre_activation_frac_bits(kind, frac_bits));
  const double out_scale = std::ldexp(1.0, frac_bits);
  double worst = 0.0;
  for (std::int32_t raw = -32768; raw <= 32767; ++raw) {
    const auto x = static_cast<std::int16_t>(raw);
    const double table = nn::activate_fixed(kind, x, frac_bits) / out_scale;
    worst = std::max(worst, std::fabs(table - activate_double(kind, raw / in_scale)));
  }
  return worst;
}

std::vector<double> pre_activation_reach(const nn::MlpF32& mlp, const std::vector<float>& points) {
  std::vector<double> ranges(mlp.layer_count, 0.0);
  observed_ranges(mlp, points, ranges);
  return ranges;
}

std::vector<double> pre_activation_bound(const nn::MlpF32& mlp, const std::vector<float>& points) {
  std::vector<double> lo, hi;
  box_of(points, mlp.layers[0].inputs, lo, hi);
  return interval_ranges(mlp, lo, hi);
}

kernel::Expected<QuantizedMlp> quantize(const nn::MlpF32& mlp, const std::vector<float>& box_points,
                                        const std::vector<float>& calibration, bool beta_head) {
  const std::uint32_t width = mlp.layers[0].inputs;
  std::vector<double> lo, hi;
  box_of(box_points, width, lo, hi);
  double input_range = 0.0;
  for (std::uint32_t i = 0; i < width; ++i) input_range = std::max({input_range, std::fabs(lo[i]), std::fabs(hi[i])});
  for (const float v : calibration) input_range = std::max(input_range, std::fabs(static_cast<double>(v)));
  const int input_frac = frac_bits_for(input_range, 15);
  if (box_points.empty() || input_frac < 0) {
    return kernel::Error{"the input box reaches " + std::to_string(input_range) + ", beyond int16 at any format"};
  }
  const std::vector<double> guaranteed = interval_ranges(mlp, lo, hi);
  std::vector<double> observed(mlp.layer_count, 0.0);
  observed_ranges(mlp, box_points, observed);
  observed_ranges(mlp, calibration, observed);

  QuantizedMlp q;
  q.weights.resize(mlp.layer_count);
  q.biases.resize(mlp.layer_count);
  q.multipliers.resize(mlp.layer_count);
  int frac_in = input_frac;
  for (std::uint32_t k = 0; k < mlp.layer_count; ++k) {
    const nn::DenseF32& layer = mlp.layers[k];
    const std::string name = "layer " + std::to_string(k);
    // The output format: the tables' for tanh and sigmoid; else what holds the pre-activations' range.
    int frac_out = nn::kTableOutputFracBits;
    if (!nn::is_q16_table(layer.activation)) {
      // (A calibration row outside the box can reach beyond its interval bound: the format holds it too.)
      const double range = guaranteed[k] <= kReachMargin * observed[k] ? std::max(guaranteed[k], observed[k])
                                                                       : kReachMargin * observed[k];
      const bool into_softplus =
          layer.activation == nn::Activation::softplus || (beta_head && k + 1 == mlp.layer_count);
      frac_out = frac_bits_for(range, into_softplus ? nn::kActivationFracBits : 15);
      if (frac_out < 0) {
        return kernel::Error{name + ": pre-activations reach " + std::to_string(range) +
                             ", beyond int16 at any format; keep float32"};
      }
    }
    const double s_in = std::ldexp(1.0, -frac_in);
    const double s_out = std::ldexp(1.0, -nn::pre_activation_frac_bits(layer.activation, frac_out));
    const double x_bound = k == 0 ? 32768.0 : nn::activation_output_bound(mlp.layers[k - 1].activation);
    // Each row's weight scale: the finest that holds its largest weight and keeps the accumulator in int32.
    std::vector<double> row_scale(layer.outputs);
    double widest_ratio = 0.0;
    for (std::uint32_t o = 0; o < layer.outputs; ++o) {
      double max_w = 0.0, sum_w = 0.0;
      for (std::uint32_t i = 0; i < layer.inputs; ++i) {
        const double w = std::fabs(static_cast<double>(layer.weights[o * layer.inputs + i]));
        max_w = std::max(max_w, w);
        sum_w += w;
      }
      const double room = 2147483647.0 - 1.0 - 0.5 * layer.inputs * x_bound;
      double s =
          std::max(max_w / kInt16Max, (std::fabs(static_cast<double>(layer.bias[o])) / s_in + sum_w * x_bound) / room);
      if (!(s > 0.0)) s = 1.0 / kInt16Max;  // an all-zero row
      row_scale[o] = s * (1.0 + 1e-9);
      widest_ratio = std::max(widest_ratio, s_in * row_scale[o] / s_out);
    }
    int shift = nn::is_q16_table(layer.activation) ? nn::kMaxTableRequantShift : nn::kMaxRequantShift;
    while (shift >= nn::kMinRequantShift && std::ldexp(widest_ratio, shift) + 0.5 > 2147483647.0) --shift;
    if (shift < nn::kMinRequantShift) {
      return kernel::Error{name + ": its requantisation multiplier needs a shift below " +
                           std::to_string(nn::kMinRequantShift)};
    }
    const std::size_t count = static_cast<std::size_t>(layer.inputs) * layer.outputs;
    q.weights[k].assign(count, 0);
    q.biases[k].assign(layer.outputs, 0);
    q.multipliers[k].assign(layer.outputs, 1);
    for (std::uint32_t o = 0; o < layer.outputs; ++o) {
      for (std::uint32_t i = 0; i < layer.inputs; ++i) {
        const std::size_t at = static_cast<std::size_t>(o) * layer.inputs + i;
        q.weights[k][at] = static_cast<std::int16_t>(std::lround(layer.weights[at] / row_scale[o]));
      }
      q.biases[k][o] = static_cast<std::int32_t>(std::llround(layer.bias[o] / (s_in * row_scale[o])));
      q.multipliers[k][o] = static_cast<std::int32_t>(
          std::max<long long>(1, std::llround(std::ldexp(s_in * row_scale[o] / s_out, shift))));
    }
    const nn::DenseQ16 candidate{layer.inputs,
                                 layer.outputs,
                                 q.weights[k].data(),
                                 q.biases[k].data(),
                                 q.multipliers[k].data(),
                                 static_cast<std::uint8_t>(shift),
                                 static_cast<std::uint8_t>(frac_in),
                                 static_cast<std::uint8_t>(frac_out),
                                 layer.activation};
    if (nn::worst_case_accumulator(candidate, static_cast<std::int32_t>(x_bound)) >= (std::int64_t{1} << 31)) {
      return kernel::Error{name + ": cannot be represented in int16 without int32 accumulator overflow"};
    }
    q.layers.push_back(candidate);
    frac_in = frac_out;
  }
  return q;
}

QuantizationReport report_quantization(const nn::MlpF32& mlp, const QuantizedMlp& fixed,
                                       const std::vector<float>& inputs) {
  QuantizationReport report;
  const std::uint32_t width = mlp.layers[0].inputs;
  const std::size_t rows = inputs.size() / width;
  std::vector<double> lo, hi;
  box_of(inputs, width, lo, hi);
  std::vector<double> observed(mlp.layer_count, 0.0);
  observed_ranges(mlp, inputs, observed);
  // Per-neuron error bounds, propagated with interval bounds of the float network. The tables' errors are
  // measured from nn/'s own tables, so a changed table changes the bound.
  const nn::MlpQ16 qm = fixed.mlp();
  const int in_frac = qm.input_frac_bits();
  std::vector<double> error(width);
  for (std::uint32_t i = 0; i < width; ++i) {
    const double excess = std::max(std::fabs(lo[i]), std::fabs(hi[i])) - format_max(in_frac);
    error[i] = 0.5 * std::ldexp(1.0, -in_frac) + std::max(0.0, excess);
  }
  const double u = std::ldexp(1.0, -24);
  for (std::uint32_t k = 0; k < mlp.layer_count; ++k) {
    const nn::DenseF32& layer = mlp.layers[k];
    const nn::DenseQ16& q = fixed.layers[k];
    const int pre_frac = nn::pre_activation_frac_bits(layer.activation, q.output_frac_bits);
    const double s_in = std::ldexp(1.0, -q.input_frac_bits), s_out = std::ldexp(1.0, -pre_frac);
    LayerQuantization info;
    info.input_frac_bits = q.input_frac_bits;
    info.output_frac_bits = q.output_frac_bits;
    info.shift = q.shift;
    info.worst_accumulator =
        nn::worst_case_accumulator(q, k == 0 ? 32768 : nn::activation_output_bound(mlp.layers[k - 1].activation));
    info.calibrated_range = observed[k];
    const double table_error = activation_table_error(layer.activation, q.output_frac_bits);
    std::vector<double> next_lo(layer.outputs), next_hi(layer.outputs), next_error(layer.outputs);
    for (std::uint32_t o = 0; o < layer.outputs; ++o) {
      // The row's weight scale, recovered from its multiplier: multiplier = s_in x scale / s_out x 2^shift.
      const double requant = std::ldexp(static_cast<double>(q.multiplier[o]), -q.shift);  // ~ s_in x scale / s_out
      // The real value a row's integers compute: integer x scale, scale = requant x s_out / s_in (the
      // multiplier's own rounding is thereby inside |w - wq| and |b - bq| below).
      const double scale = requant * s_out / s_in;
      double z_lo = layer.bias[o], z_hi = layer.bias[o], bound = 0.0, magnitude = std::fabs(layer.bias[o]);
      for (std::uint32_t i = 0; i < layer.inputs; ++i) {
        const double w = layer.weights[o * layer.inputs + i];
        const double wq = q.weights[o * layer.inputs + i] * scale;
        const double x_max = std::max(std::fabs(lo[i]), std::fabs(hi[i]));
        info.max_abs_weight = std::max(info.max_abs_weight, std::fabs(w));
        info.max_weight_rounding = std::max(info.max_weight_rounding, std::fabs(w - wq));
        z_lo += std::min(w * lo[i], w * hi[i]);
        z_hi += std::max(w * lo[i], w * hi[i]);
        bound += std::fabs(wq) * error[i] + std::fabs(w - wq) * x_max;
        magnitude += std::fabs(w) * x_max;
      }
      // Bias rounding and the output's rounding. With the scale taken from the
      // multiplier, wq and the bias are what the integers compute exactly, so the multiplier's own rounding is
      // inside |w - wq| and |b - bq|.
      // The requantisation rounds twice: the product's high word (half a unit of 2^(32 - shift) outputs), then the
      // shift (half an output unit).
      bound += std::fabs(layer.bias[o] - q.bias[o] * s_in * scale) + (0.5 + std::ldexp(0.5, 32 - q.shift)) * s_out;
      // The float network's own rounding: a float32 sum of n + 1 terms is within gamma_(n+1) of the exact sum
      // of their magnitudes, and its activation within a few ulps.
      const double n = layer.inputs + 1.0;
      bound += n * u / (1.0 - n * u) * magnitude;
      info.pre_activation_bound = std::max({info.pre_activation_bound, std::fabs(z_lo), std::fabs(z_hi)});
      const double excess = std::max(std::fabs(z_lo), std::fabs(z_hi)) + bound - format_max(pre_frac);
      next_error[o] = lipschitz(layer.activation) * bound + table_error +
                      saturation_error(layer.activation, excess, pre_frac) +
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
  const int out_frac = qm.output_frac_bits();
  const double softplus_error = activation_table_error(nn::Activation::softplus, out_frac);
  double action_bound = 1.0 / 32768.0 + 1e-5;
  for (int o = 0; o < 2 && o < static_cast<int>(lo.size()); ++o) {
    const double excess = std::max(std::fabs(lo[o]), std::fabs(hi[o])) + error[o] - format_max(out_frac);
    action_bound += 0.25 * (error[o] + softplus_error + std::max(0.0, excess) + (excess > 0.0 ? 1e-3 : 0.0));
  }
  report.action_error_bound = action_bound;
  // Measured errors over the inputs themselves.
  const nn::MlpF32 f = mlp;
  std::vector<float> scratch(nn::scratch_elements(f, 1));
  std::vector<std::int16_t> scratch_q(nn::scratch_elements(qm, 1));
  std::vector<std::int16_t> in_q(width);
  const double out_scale = std::ldexp(1.0, -out_frac);
  double output_sum = 0.0, action_sum = 0.0;
  for (std::size_t r = 0; r < rows; ++r) {
    float out[2];
    std::int16_t out_q[2];
    nn::forward(f, inputs.data() + r * width, 1, out, scratch.data());
    for (std::uint32_t i = 0; i < width; ++i) in_q[i] = nn::to_fixed(inputs[r * width + i], in_frac);
    nn::forward(qm, in_q.data(), 1, out_q, scratch_q.data());
    for (int o = 0; o < 2; ++o) {
      const double e = std::fabs(out_q[o] * out_scale - out[o]);
      report.worst_output_error = std::max(report.worst_output_error, e);
      output_sum += e;
    }
    const double a = nn::beta_head(out[0], out[1]).mean;
    const double aq = nn::beta_mean_q15(out_q[0], out_q[1], out_frac) / 32768.0;
    report.worst_action_error = std::max(report.worst_action_error, std::fabs(a - aq));
    action_sum += std::fabs(a - aq);
  }
  report.mean_output_error = rows == 0 ? 0.0 : output_sum / (2.0 * static_cast<double>(rows));
  report.mean_action_error = rows == 0 ? 0.0 : action_sum / static_cast<double>(rows);
  return report;
}

}  // namespace learner
