// Policy inference throughput on one thread: decisions per second of the paper's 11-32-32-2 policy, float32 and
// int16 fixed point, one observation at a time and in batches of 1,000.
#include <benchmark/benchmark.h>

#include <vector>

#include "learner/float_mlp.hpp"
#include "learner/quantizer.hpp"
#include "nn/mlp.hpp"

namespace {

const learner::FloatMlp& policy() {
  static const learner::FloatMlp net = learner::initial_mlp({11, 32, 32, 2}, nn::Activation::tanh, 3, 1);
  return net;
}

void BM_PolicyFloat32(benchmark::State& bench) {
  const auto batch = static_cast<std::uint32_t>(bench.range(0));
  const nn::MlpF32 mlp = policy().mlp();
  std::vector<float> in(11u * batch, 0.3f), out(2u * batch), scratch(nn::scratch_elements(mlp, batch));
  for (std::size_t i = 0; i < in.size(); ++i) in[i] = 0.001f * static_cast<float>(i % 997);
  for (auto _ : bench) {
    nn::forward(mlp, in.data(), batch, out.data(), scratch.data());
    benchmark::DoNotOptimize(out.data());
  }
  bench.SetItemsProcessed(bench.iterations() * batch);  // decisions
}
BENCHMARK(BM_PolicyFloat32)->Arg(1)->Arg(1000);

void BM_PolicyInt16(benchmark::State& bench) {
  const auto batch = static_cast<std::uint32_t>(bench.range(0));
  static const learner::QuantizedMlp q = learner::quantize(policy().mlp()).value();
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
