// The quantizer: on 10,000 observations recorded from a real simulation (the intersection, CityFlow's driver),
// the fixed-point policy's action never differs from the float policy's by more than the bound the quantizer
// reports, and every layer's accumulator bound is below 2^31.
#include "learner/export/quantizer.hpp"

#include "learner/data/feature_rows.hpp"
#include "learner/export/quantization_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "kernel/model_builder.hpp"
#include "kernel/observation_features.hpp"
#include "kernel/simulator.hpp"
#include "kernel/spec/scenario_catalog.hpp"
#include "learner/nets/float_mlp.hpp"
#include "nn/beta_head.hpp"

namespace {

std::vector<float> recorded_observations(std::size_t count) {
  kernel::ModelOptions options;
  options.duration_ms = 600'000;
  const kernel::Model model = kernel::build_model(kernel::spec::load_scenario("intersection").value(), options).value();
  kernel::Simulator simulator(model);
  kernel::State state(model);
  learner::FeatureRows recorder(model, 1, count);
  for (int k = 0; k < 600 && recorder.rows() < count; ++k) simulator.step(state, &recorder);
  EXPECT_EQ(recorder.rows(), count);
  return recorder.features;
}

TEST(Quantizer, TheFixedPointActionStaysWithinTheReportedBoundOnRecordedObservations) {
  const std::vector<float> observations = recorded_observations(10'000);
  learner::FloatMlp policy = learner::initial_mlp({11, 32, 32, 2}, nn::Activation::tanh, 5, 1);
  for (std::size_t k = 0; k < policy.biases.size(); ++k) {
    for (std::size_t o = 0; o < policy.biases[k].size(); ++o)
      policy.biases[k][o] = 0.05f * static_cast<float>(o % 7) - 0.15f;
  }
  // Formats from the feature box's points and, as calibration, the observations themselves.
  const learner::QuantizedMlp fixed = learner::quantize_over_its_box(policy.mlp(), observations).value();
  ASSERT_EQ(fixed.layers.size(), 3u);
  const learner::QuantizationReport report = learner::report_quantization(policy.mlp(), fixed, observations);
  for (std::size_t k = 0; k < report.layers.size(); ++k) {
    const learner::LayerQuantization& layer = report.layers[k];
    std::printf(
        "layer %zu: Q%d.%d outputs, shift %d (max |w| %.3f, rounding %.2e), accumulator bound %lld, "
        "|pre-act| <= %.3f\n",
        k, 15 - layer.output_frac_bits, layer.output_frac_bits, layer.shift, layer.max_abs_weight,
        layer.max_weight_rounding, static_cast<long long>(layer.worst_accumulator), layer.pre_activation_bound);
    EXPECT_LT(layer.worst_accumulator, std::int64_t{1} << 31);
  }
  std::printf("outputs: worst %.2e, mean %.2e; action: worst %.2e, mean %.2e, bound %.2e\n", report.worst_output_error,
              report.mean_output_error, report.worst_action_error, report.mean_action_error, report.action_error_bound);
  // Every observation, one by one, against the bound.
  const nn::MlpF32 f = policy.mlp();
  const nn::MlpQ16 q = fixed.mlp();
  std::vector<float> scratch(nn::scratch_elements(f, 1));
  std::vector<std::int16_t> scratch_q(nn::scratch_elements(q, 1));
  for (std::size_t r = 0; r < observations.size() / 11; ++r) {
    float out[2];
    std::int16_t in_q[11], out_q[2];
    nn::forward(f, observations.data() + 11 * r, 1, out, scratch.data());
    for (int i = 0; i < 11; ++i) in_q[i] = nn::to_fixed(observations[11 * r + i], q.input_frac_bits());
    nn::forward(q, in_q, 1, out_q, scratch_q.data());
    const double difference = std::fabs(nn::beta_head(out[0], out[1]).mean -
                                        nn::beta_mean_q15(out_q[0], out_q[1], q.output_frac_bits()) / 32768.0);
    ASSERT_LE(difference, report.action_error_bound) << "observation " << r;
  }
  EXPECT_LE(report.worst_action_error, report.action_error_bound);
  EXPECT_LT(report.action_error_bound, 0.05) << "a bound this loose says nothing";
}

TEST(Quantizer, ChoosesTheFormatsScalesAndShiftTheDocumentedRulesGive) {
  std::vector<float> w = {3.0f, -0.5f}, b = {0.0f};
  const nn::DenseF32 layer{2, 1, w.data(), b.data(), nn::Activation::identity};
  // The box [-1, 1]^2, given by its corners: z = 3 x0 - 0.5 x1 reaches 2.5 at them and 3.5 on the box.
  const learner::QuantizedMlp fixed = learner::quantize({&layer, 1}, {-1.0f, -1.0f, 1.0f, 1.0f}).value();
  const nn::DenseQ16& q = fixed.layers[0];
  EXPECT_EQ(q.input_frac_bits, 14);   // 1 x 2^15 = 32768 does not fit int16, 2^14 does
  EXPECT_EQ(q.output_frac_bits, 13);  // min(3.5, 1.25 x 2.5 = 3.125) x 2^13 = 25600 fits, x 2^14 does not
  // The row's scale is 3 / 32767 (its largest weight; the accumulator bound, 3.5 x 32768 / 2^31, is smaller).
  EXPECT_EQ(fixed.weights[0][0], 32767);
  EXPECT_EQ(fixed.weights[0][1], -5461);  // -0.5 / (3 / 32767) = -5461.2
  // multiplier / 2^shift = 2^-14 x (3 / 32767) / 2^-13 = 4.58e-5 with the multiplier below 2^31: shift 45.
  EXPECT_EQ(q.shift, 45);
  EXPECT_NEAR(q.multiplier[0], std::ldexp(0.5 * 3.0 / 32767.0, 45), 3.0);  // the scale's 1e-9 margin
}

TEST(Quantizer, CalibrationRowsWidenAFormatTheyReachBeyond) {
  std::vector<float> w = {3.0f, -0.5f}, b = {0.0f};
  const nn::DenseF32 layer{2, 1, w.data(), b.data(), nn::Activation::identity};
  // Without calibration: Q2.13 (above). A real point at (1.2, -1) reaches 4.1 (outside the box's corners, and the
  // interval bound 3.5 of the box itself): 1.25 x 4.1 = 5.1 needs Q3.12.
  const learner::QuantizedMlp wider = learner::quantize({&layer, 1}, {-1.0f, -1.0f, 1.0f, 1.0f}, {1.2f, -1.0f}).value();
  EXPECT_EQ(wider.layers[0].output_frac_bits, 12);
}

TEST(Quantizer, RequantisesByMultiplyAndShiftAsDocumented) {
  // t = floor((acc x m + 2^31) / 2^32), pre = saturate16(floor((t + 2^(shift - 33)) / 2^(shift - 32))). With
  // m = 2^30 and shift 33: t = round(acc / 4) and pre = round(t / 2), halves up.
  EXPECT_EQ(nn::requantize(6, 1 << 30, 33), 1);     // t = 2, pre = 1
  EXPECT_EQ(nn::requantize(4, 1 << 30, 33), 1);     // t = 1, 0.5 -> 1
  EXPECT_EQ(nn::requantize(-4, 1 << 30, 33), 0);    // t = -1, -0.5 -> 0
  EXPECT_EQ(nn::requantize(12, 1 << 30, 33), 2);    // t = 3, 1.5 -> 2
  EXPECT_EQ(nn::requantize(-12, 1 << 30, 33), -1);  // t = -3 (-2.5 up), -1.5 -> -1
  EXPECT_EQ(nn::requantize(-13, 1 << 30, 33), -1);  // t = -3 (-3.25), -1.5 -> -1: twice rounded, not -1.625 -> -2
  EXPECT_EQ(nn::requantize(1 << 20, 1 << 30, 33), 32767);  // 131072 saturates
  EXPECT_EQ(nn::requantize(-(1 << 20), 1 << 30, 33), -32768);
  EXPECT_EQ(nn::requantize(123456789, 1518500250, 62), 0);   // 123456789 x 0.7071 / 2^31 rounds to 0
  EXPECT_EQ(nn::requantize(2147483647, 2147483647, 62), 1);  // t = 2^30 - 1, then 1.4999... -> 1
}

TEST(Quantizer, RefusesALayerNoFormatCanHoldNamingIt) {
  // tanh(1) x 60000 = 45695 > 32767: beyond int16 even with no fractional bits.
  std::vector<float> w0 = {1.0f}, b0 = {0.0f}, w1 = {60000.0f}, b1 = {0.0f};
  const nn::DenseF32 layers[2] = {{1, 1, w0.data(), b0.data(), nn::Activation::tanh},
                                  {1, 1, w1.data(), b1.data(), nn::Activation::identity}};
  const kernel::Expected<learner::QuantizedMlp> fixed = learner::quantize({layers, 2}, {-1.0f, 1.0f});
  ASSERT_FALSE(fixed.ok());
  EXPECT_EQ(fixed.error().message.rfind("layer 1: pre-activations reach", 0), 0u) << fixed.error().message;
}

}  // namespace
