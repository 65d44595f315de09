// Micro-benchmark of CanonicalHasher: 64-bit words absorbed per second, the cost of per-step state hashes.
#include <benchmark/benchmark.h>

#include "kernel/canonical_hash.hpp"

namespace {

void BM_CanonicalHashWords(benchmark::State& state) {
  const auto words = static_cast<std::uint64_t>(state.range(0));
  for (auto _ : state) {
    kernel::CanonicalHasher hasher;
    for (std::uint64_t w = 0; w < words; ++w) hasher.add_u64(w);
    benchmark::DoNotOptimize(hasher.digest());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetBytesProcessed(state.iterations() * state.range(0) * 8);
}
BENCHMARK(BM_CanonicalHashWords)->Arg(1000)->Arg(100000);

}  // namespace
