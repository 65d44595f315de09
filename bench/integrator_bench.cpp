// The cost of integrating through SUNDIALS: the kernel's Integrator (ERKStep, classic RK4, our N_Vector) against
// a hand-fused RK4 loop over the same system (route, speed, acceleration with a per-vehicle jerk), same vehicle
// counts, one 1 s step per interval as in the ideal dynamics. DESIGN.md section 8 asks for at most 2x at 1,000.
#include <benchmark/benchmark.h>

#include <vector>

#include "dynamics/integrator.hpp"
#include "kernel/model.hpp"

namespace {

std::vector<double> initial_dynamics(std::size_t n) {
  std::vector<double> y(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    y[i] = 10.0 * static_cast<double>(i);
    y[n + i] = 5.0 + 0.001 * static_cast<double>(i);
    y[2 * n + i] = 0.1;
  }
  return y;
}

void BM_SundialsErkStep(benchmark::State& bench) {
  const auto n = static_cast<std::uint32_t>(bench.range(0));
  kernel::Model model;
  model.max_running = n;
  kernel::Integrator integrator(model, n);
  std::vector<double> y = initial_dynamics(n);
  const std::vector<double> jerk(n, -0.01);
  double t = 0.0;
  for (auto _ : bench) {
    integrator.advance(y, n, jerk, t);
    t += 1.0;
    benchmark::DoNotOptimize(y.data());
  }
  bench.SetItemsProcessed(bench.iterations() * n);  // vehicle-steps
}
BENCHMARK(BM_SundialsErkStep)->Arg(100)->Arg(1000)->Arg(10000);

void BM_HandFusedRk4(benchmark::State& bench) {
  const auto n = static_cast<std::size_t>(bench.range(0));
  std::vector<double> y = initial_dynamics(n);
  const std::vector<double> jerk(n, -0.01);
  const double h = 1.0;
  for (auto _ : bench) {
    double* s = y.data();
    double* v = s + n;
    double* a = s + 2 * n;
    for (std::size_t i = 0; i < n; ++i) {
      // k1..k4 of (s' = v, v' = a, a' = j), fused per vehicle.
      const double j = jerk[i];
      const double s1 = v[i], v1 = a[i], a1 = j;
      const double s2 = v[i] + 0.5 * h * v1, v2 = a[i] + 0.5 * h * a1, a2 = j;
      const double s3 = v[i] + 0.5 * h * v2, v3 = a[i] + 0.5 * h * a2, a3 = j;
      const double s4 = v[i] + h * v3, v4 = a[i] + h * a3, a4 = j;
      s[i] += h / 6.0 * (s1 + 2.0 * s2 + 2.0 * s3 + s4);
      const double vn = v[i] + h / 6.0 * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
      v[i] = vn < 0.0 ? 0.0 : vn;
      a[i] += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    }
    benchmark::DoNotOptimize(y.data());
  }
  bench.SetItemsProcessed(bench.iterations() * static_cast<std::int64_t>(n));
}
BENCHMARK(BM_HandFusedRk4)->Arg(100)->Arg(1000)->Arg(10000);

}  // namespace
