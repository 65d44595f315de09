// The quantizer: on 10,000 observations recorded from a real simulation (the intersection, CityFlow's driver),
// the fixed-point policy's action never differs from the float policy's by more than the bound the quantizer
// reports, and every layer's accumulator bound is below 2^31.
#include "learner/export/quantizer.hpp"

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

class FeatureRecorder final : public kernel::ObservationSink {
 public:
  FeatureRecorder(const kernel::Model& model, std::size_t limit) : model_(model), limit_(limit) {}
  void on_point(const kernel::DensePoint& point) override {
    if (rows() >= limit_) return;
    float f[kernel::kFeatureCount];
    kernel::observation_features(model_, point, f);
    features.insert(features.end(), f, f + kernel::kFeatureCount);
  }
  void on_exit(std::uint32_t, std::int64_t, std::int64_t) override {}
  std::size_t rows() const { return features.size() / kernel::kFeatureCount; }
  std::vector<float> features;

 private:
  const kernel::Model& model_;
  std::size_t limit_;
};

std::vector<float> recorded_observations(std::size_t count) {
  kernel::ModelOptions options;
  options.duration_ms = 600'000;
  const kernel::Model model = kernel::build_model(kernel::spec::load_scenario("intersection").value(), options).value();
  kernel::Simulator simulator(model);
  kernel::State state(model);
  FeatureRecorder recorder(model, count);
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
  const learner::QuantizedMlp fixed = learner::quantize(policy.mlp()).value();
  ASSERT_EQ(fixed.layers.size(), 3u);
  const learner::QuantizationReport report = learner::report_quantization(policy.mlp(), fixed, observations);
  for (std::size_t k = 0; k < report.layers.size(); ++k) {
    const learner::LayerQuantization& layer = report.layers[k];
    std::printf("layer %zu: 2^-%d weights (max |w| %.3f, rounding %.2e), accumulator bound %lld, |pre-act| <= %.3f\n",
                k, layer.weight_frac_bits, layer.max_abs_weight, layer.max_weight_rounding,
                static_cast<long long>(layer.worst_accumulator), layer.pre_activation_bound);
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
    for (int i = 0; i < 11; ++i) in_q[i] = nn::to_q12(observations[11 * r + i]);
    nn::forward(q, in_q, 1, out_q, scratch_q.data());
    const double difference =
        std::fabs(nn::beta_head(out[0], out[1]).mean - nn::beta_mean_q15(out_q[0], out_q[1]) / 32768.0);
    ASSERT_LE(difference, report.action_error_bound) << "observation " << r;
  }
  EXPECT_LE(report.worst_action_error, report.action_error_bound);
  EXPECT_LT(report.action_error_bound, 0.05) << "a bound this loose says nothing";
}

TEST(Quantizer, ChoosesFewerFractionalBitsForLargerWeights) {
  std::vector<float> w = {3.0f, -0.5f}, b = {0.0f};
  const nn::DenseF32 layer{2, 1, w.data(), b.data(), nn::Activation::identity};
  const learner::QuantizedMlp fixed = learner::quantize({&layer, 1}).value();
  EXPECT_EQ(fixed.layers[0].weight_frac_bits, 13);  // 3 * 2^13 = 24576 fits, 3 * 2^14 does not
  EXPECT_EQ(fixed.weights[0][0], 24576);
  EXPECT_EQ(fixed.weights[0][1], -4096);
}

TEST(Quantizer, RefusesALayerNoFractionalBitsCanHoldNamingIt) {
  std::vector<float> w0 = {1.0f}, b0 = {0.0f}, w1 = {40000.0f}, b1 = {0.0f};  // 40000 > int16 even at 2^0
  const nn::DenseF32 layers[2] = {{1, 1, w0.data(), b0.data(), nn::Activation::tanh},
                                  {1, 1, w1.data(), b1.data(), nn::Activation::identity}};
  const kernel::Expected<learner::QuantizedMlp> fixed = learner::quantize({layers, 2});
  ASSERT_FALSE(fixed.ok());
  EXPECT_EQ(fixed.error().message.rfind("layer 1: cannot be represented in int16", 0), 0u) << fixed.error().message;
}

}  // namespace
