// The output side of `imin simulate`: trajectory rows per second from TrajectoryRowFormatter against the
// reference append_trajectory_row (std::to_chars for every number), over the recorded points of 15 minutes of
// Hangzhou 4x4, and StateDigester against digest_state over the same run's states (one hashed per step, as run.log
// does). Nothing is written to disk here; bench/simulate-end-to-end measures the whole command.
#include <benchmark/benchmark.h>

#include <vector>

#include "formats/trajectory_csv.hpp"
#include "formats/trajectory_row_formatter.hpp"
#include "kernel/model_builder.hpp"
#include "kernel/simulator.hpp"
#include "kernel/spec/scenario_catalog.hpp"
#include "kernel/state_hash.hpp"

namespace {

const kernel::Model& hangzhou() {
  static const kernel::Model model = [] {
    kernel::ModelOptions options;
    options.duration_ms = 900'000;
    options.use_signal_plan = false;
    return kernel::build_model(kernel::spec::load_scenario("hangzhou_4x4").value(), options).value();
  }();
  return model;
}

struct Recorder final : kernel::ObservationSink {
  const kernel::Model& model;
  std::vector<kernel::DensePoint> points;
  explicit Recorder(const kernel::Model& m) : model(m) {}
  void on_point(const kernel::DensePoint& p) override {
    if (!model.is_link(p.drivable)) points.push_back(p);
  }
  void on_exit(std::uint32_t, std::int64_t, std::int64_t) override {}
};

const std::vector<kernel::DensePoint>& recorded_points() {
  static const std::vector<kernel::DensePoint> points = [] {
    Recorder recorder(hangzhou());
    kernel::Simulator simulator(hangzhou());
    kernel::State state(hangzhou());
    for (int k = 0; k < 900; ++k) simulator.step(state, &recorder);
    return recorder.points;
  }();
  return points;
}

void BM_RowsFormatted(benchmark::State& bench) {
  const std::vector<kernel::DensePoint>& points = recorded_points();
  std::vector<char> buffer(1 << 20);
  std::size_t bytes = 0;
  for (auto _ : bench) {
    imin_app::TrajectoryRowFormatter formatter(hangzhou());
    char* at = buffer.data();
    for (const kernel::DensePoint& p : points) {
      if (at + formatter.max_row_bytes() > buffer.data() + buffer.size()) at = buffer.data();
      char* end = formatter.format(p, at);
      bytes += static_cast<std::size_t>(end - at);
      at = end;
    }
    benchmark::DoNotOptimize(buffer.data());
  }
  bench.counters["rows_per_s"] =
      benchmark::Counter(static_cast<double>(points.size()), benchmark::Counter::kIsIterationInvariantRate);
  bench.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}
BENCHMARK(BM_RowsFormatted)->Unit(benchmark::kMillisecond);

void BM_RowsAppendedByTheReference(benchmark::State& bench) {
  const std::vector<kernel::DensePoint>& points = recorded_points();
  std::string text;
  for (auto _ : bench) {
    for (const kernel::DensePoint& p : points) {
      if (text.size() > (1 << 20)) text.clear();
      imin_app::append_trajectory_row(hangzhou(), p, text);
    }
    benchmark::DoNotOptimize(text.data());
  }
  bench.counters["rows_per_s"] =
      benchmark::Counter(static_cast<double>(points.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RowsAppendedByTheReference)->Unit(benchmark::kMillisecond);

// Every step's digest of the run, by the digester (arg 1) or digest_state (arg 0); the stepping is paused out.
void BM_RunLogDigests(benchmark::State& bench) {
  const bool digester = bench.range(0) == 1;
  std::uint64_t sink = 0;
  for (auto _ : bench) {
    bench.PauseTiming();
    kernel::Simulator simulator(hangzhou());
    kernel::State state(hangzhou());
    kernel::StateDigester digests(hangzhou().spawns.size());
    bench.ResumeTiming();
    for (int k = 0; k < 900; ++k) {
      bench.PauseTiming();
      simulator.step(state, nullptr);
      bench.ResumeTiming();
      sink += digester ? digests.digest(state).total : kernel::digest_state(state).total;
    }
  }
  benchmark::DoNotOptimize(sink);
  bench.counters["steps_per_s"] = benchmark::Counter(900.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_RunLogDigests)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
