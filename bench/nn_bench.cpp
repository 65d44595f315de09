// Policy inference throughput on one thread: decisions per second of the paper's 11-32-32-2 policy (tanh hidden
// layers), float32 and int16 fixed point, one observation at a time and in batches of 1,000. Float32 runs the
// reference kernel (one scalar sum per output) and forward() on every SIMD level this processor has, with the
// weights by input that the kernel's policy driver prepares (PolicyPrepared) and without them, and a relu variant
// that has no tanh.
#include <benchmark/benchmark.h>

#include <vector>

#include "learner/export/quantization_check.hpp"
#include "learner/nets/float_mlp.hpp"
#include "nn/mlp.hpp"

namespace {

const learner::FloatMlp& policy() {
  static const learner::FloatMlp net = learner::initial_mlp({11, 32, 32, 2}, nn::Activation::tanh, 3, 1);
  return net;
}

// The policy with its weights by input, as kernel::Simulator::set_policy makes it.
const nn::MlpF32& prepared_policy() {
  static std::vector<float> storage(nn::weights_by_input_elements(policy().mlp()));
  static std::vector<nn::DenseF32> layers(policy().mlp().layer_count);
  static const nn::MlpF32 mlp = nn::with_weights_by_input(policy().mlp(), storage.data(), layers.data());
  return mlp;
}

// Runs `forward` over `batch` rows of fixed inputs; counts decisions.
template <class Forward>
void run_float32(benchmark::State& bench, const nn::MlpF32& mlp, Forward forward) {
  const auto batch = static_cast<std::uint32_t>(bench.range(0));
  std::vector<float> in(11u * batch, 0.3f), out(2u * batch), scratch(nn::scratch_elements(mlp, batch));
  for (std::size_t i = 0; i < in.size(); ++i) in[i] = 0.001f * static_cast<float>(i % 997);
  for (auto _ : bench) {
    forward(mlp, in.data(), batch, out.data(), scratch.data());
    benchmark::DoNotOptimize(out.data());
  }
  bench.SetItemsProcessed(bench.iterations() * batch);  // decisions
}

void BM_PolicyFloat32Reference(benchmark::State& bench) { run_float32(bench, policy().mlp(), nn::forward_reference); }
BENCHMARK(BM_PolicyFloat32Reference)->Arg(1)->Arg(1000);

// forward() on the level given as the second argument (0 scalar, 1 SSE2, 2 AVX2, 3 AVX-512); skipped when absent.
void run_level(benchmark::State& bench, const nn::MlpF32& mlp) {
  const auto level = static_cast<nn::SimdLevel>(bench.range(1));
  if (!nn::simd_level_available(level)) {
    bench.SkipWithError("this processor lacks the level");
    return;
  }
  run_float32(bench, mlp, [level](const nn::MlpF32& m, const float* in, std::uint32_t batch, float* out, float* s) {
    nn::forward_at(level, m, in, batch, out, s);
  });
}

void BM_PolicyFloat32Prepared(benchmark::State& bench) { run_level(bench, prepared_policy()); }
BENCHMARK(BM_PolicyFloat32Prepared)->ArgsProduct({{1, 1000}, {1, 2, 3}});

void BM_PolicyFloat32(benchmark::State& bench) { run_level(bench, policy().mlp()); }
BENCHMARK(BM_PolicyFloat32)->ArgsProduct({{1, 1000}, {1, 2, 3}});

// The same shape with relu hidden layers on the best level: the multiply-adds alone, to show what the 64 tanh of a
// decision cost (docs/NN.md).
void BM_PolicyFloat32ReluHidden(benchmark::State& bench) {
  static const learner::FloatMlp relu = learner::initial_mlp({11, 32, 32, 2}, nn::Activation::relu, 3, 1);
  run_float32(bench, relu.mlp(), [](const nn::MlpF32& m, const float* in, std::uint32_t batch, float* out, float* s) {
    nn::forward(m, in, batch, out, s);
  });
}
BENCHMARK(BM_PolicyFloat32ReluHidden)->Arg(1000);

void BM_PolicyInt16(benchmark::State& bench) {
  const auto batch = static_cast<std::uint32_t>(bench.range(0));
  static const learner::QuantizedMlp q = learner::quantize_over_its_box(policy().mlp()).value();
  const nn::MlpQ16 mlp = q.mlp();
  std::vector<std::int16_t> in(11u * batch), out(2u * batch), scratch(nn::scratch_elements(mlp, batch));
  for (std::size_t i = 0; i < in.size(); ++i) in[i] = static_cast<std::int16_t>(4 * (i % 997));
  for (auto _ : bench) {
    nn::forward(mlp, in.data(), batch, out.data(), scratch.data());
    benchmark::DoNotOptimize(out.data());
  }
  bench.SetItemsProcessed(bench.iterations() * batch);
}
BENCHMARK(BM_PolicyInt16)->Arg(1)->Arg(1000);

}  // namespace
