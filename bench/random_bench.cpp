// Micro-benchmarks of the random layer: raw Philox draws and each sampler, in draws per second on one thread.
#include <benchmark/benchmark.h>

#include "kernel/random/random_stream.hpp"
#include "kernel/random/samplers.hpp"

namespace {

using kernel::random::RandomStream;

void BM_RandomStreamNextU64(benchmark::State& state) {
  RandomStream stream(1, 0);
  for (auto _ : state) benchmark::DoNotOptimize(stream.next_u64());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RandomStreamNextU64);

void BM_Uniform01(benchmark::State& state) {
  RandomStream stream(1, 0);
  for (auto _ : state) benchmark::DoNotOptimize(kernel::random::uniform01(stream));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Uniform01);

void BM_StandardNormal(benchmark::State& state) {
  RandomStream stream(1, 0);
  for (auto _ : state) benchmark::DoNotOptimize(kernel::random::standard_normal(stream));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StandardNormal);

void BM_BetaVariate(benchmark::State& state) {
  const double shape = static_cast<double>(state.range(0)) / 10.0;
  RandomStream stream(1, 0);
  for (auto _ : state) benchmark::DoNotOptimize(kernel::random::beta_variate(stream, shape, shape + 1.0));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BetaVariate)->Arg(5)->Arg(20)->Arg(100);

}  // namespace
