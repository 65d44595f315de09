// Kernel throughput in vehicle-steps per second (one thread): Hangzhou 4x4 for one hour with the `cityflow`
// driver (CityFlow itself: 1.7-2.0 M/s on this machine, reference/cityflow-notes.md section 5), rings of 100,
// 1,000 and 10,000 IDM vehicles and synthetic grids. The build phase is outside the timed region.
#include <benchmark/benchmark.h>

#include <string>

#include "kernel/model_builder.hpp"
#include "kernel/simulator.hpp"
#include "kernel/spec/scenario_catalog.hpp"

namespace {

kernel::Model model_for(const std::string& name, kernel::DriverKind driver, double duration_s) {
  kernel::ModelOptions options;
  options.driver = driver;
  options.duration_ms = static_cast<std::int64_t>(duration_s * 1000);
  options.use_signal_plan = false;
  return kernel::build_model(kernel::spec::load_scenario(name).value(), options).value();
}

// Steps a fresh State of `model` through its duration per iteration; reports vehicle-steps per second and the
// mean number of running vehicles.
void run(benchmark::State& bench, const kernel::Model& model) {
  kernel::Simulator simulator(model);
  const kernel::State initial(model);
  kernel::State state(model);
  const std::int64_t steps = model.duration_ms / model.interval_ms;
  std::uint64_t vehicle_steps = 0;
  for (auto _ : bench) {
    bench.PauseTiming();
    state = initial;
    bench.ResumeTiming();
    for (std::int64_t k = 0; k < steps; ++k) simulator.step(state, nullptr);
    vehicle_steps += state.counters().vehicle_steps;
    benchmark::DoNotOptimize(state.counters().vehicle_steps);
  }
  bench.counters["vehicle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(vehicle_steps), benchmark::Counter::kIsRate);
  bench.counters["mean_running"] =
      static_cast<double>(state.counters().vehicle_steps) / static_cast<double>(steps);
}

void BM_Hangzhou4x4OneHourCityflow(benchmark::State& bench) {
  static const kernel::Model model = model_for("hangzhou_4x4", kernel::DriverKind::cityflow, 3600);
  run(bench, model);
}
BENCHMARK(BM_Hangzhou4x4OneHourCityflow)->Unit(benchmark::kMillisecond);

void BM_RingIdm(benchmark::State& bench) {
  const kernel::Model model =
      model_for("ring:" + std::to_string(bench.range(0)), kernel::DriverKind::idm, 300);
  run(bench, model);
}
BENCHMARK(BM_RingIdm)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_RingCityflow(benchmark::State& bench) {
  const kernel::Model model =
      model_for("ring:" + std::to_string(bench.range(0)), kernel::DriverKind::cityflow, 300);
  run(bench, model);
}
BENCHMARK(BM_RingCityflow)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);

// Grids sized for about 100, 1,000 and 10,000 running vehicles (see mean_running).
void BM_GridCityflow(benchmark::State& bench) {
  const std::string size = std::to_string(bench.range(0)) + "x" + std::to_string(bench.range(0));
  const kernel::Model model = model_for("grid:" + size, kernel::DriverKind::cityflow, 900);
  run(bench, model);
}
BENCHMARK(BM_GridCityflow)->Arg(1)->Arg(4)->Arg(24)->Unit(benchmark::kMillisecond);

}  // namespace
