// The cost of integrating through SUNDIALS: the kernel's Integrator (ERKStep, classic RK4, our N_Vector) against
// a hand-fused RK4 loop over the same system (route, speed, acceleration with a per-vehicle jerk), same vehicle
// counts, one 1 s step per interval as in the ideal dynamics. DESIGN.md section 8 asks for at most 2x at 1,000.
// BM_IntegratorIdealFused is the Integrator's own path for the ideal dynamics (ideal_rk4.hpp: ERKStep's
// arithmetic, bit-identical, in one pass), which the kernel uses since 2026-12-18.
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

// The kernel's Integrator on the ideal dynamics through `path`: ERKStep, or the fused pass the kernel uses.
void run_ideal(benchmark::State& bench, kernel::IdealPath path) {
  const auto n = static_cast<std::uint32_t>(bench.range(0));
  kernel::Model model;
  model.max_running = n;
  kernel::Integrator integrator(model, n, path);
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

void BM_SundialsErkStep(benchmark::State& bench) { run_ideal(bench, kernel::IdealPath::sundials); }
BENCHMARK(BM_SundialsErkStep)->Arg(100)->Arg(1000)->Arg(10000);

void BM_IntegratorIdealFused(benchmark::State& bench) { run_ideal(bench, kernel::IdealPath::fused); }
BENCHMARK(BM_IntegratorIdealFused)->Arg(100)->Arg(1000)->Arg(10000);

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

// The lagged dynamics (first-order actuator lag, rolling resistance, air drag), 10 RK4 steps per 1 s interval:
// a right-hand side with more arithmetic per vehicle, as a real vehicle model has.
void BM_SundialsErkStepLagged(benchmark::State& bench) {
  const auto n = static_cast<std::uint32_t>(bench.range(0));
  kernel::Model model;
  model.max_running = n;
  model.dynamics = kernel::DynamicsMode::lagged;
  model.substeps = 10;
  kernel::Integrator integrator(model, n);
  std::vector<double> y = initial_dynamics(n);
  const std::vector<double> command(n, 0.2);
  double t = 0.0;
  for (auto _ : bench) {
    integrator.advance(y, n, command, t);
    t += 1.0;
    benchmark::DoNotOptimize(y.data());
  }
  bench.SetItemsProcessed(bench.iterations() * n * 10);  // vehicle-steps of 0.1 s
}
BENCHMARK(BM_SundialsErkStepLagged)->Arg(1000);

void BM_HandFusedRk4Lagged(benchmark::State& bench) {
  const auto n = static_cast<std::size_t>(bench.range(0));
  std::vector<double> y = initial_dynamics(n);
  const std::vector<double> command(n, 0.2);
  const kernel::LaggedDynamics lag;
  const double h = 0.1;
  const auto rhs = [&](double v, double a, double u, double* ds, double* dv, double* da) {
    const double moving = v > 0.0 ? 1.0 : 0.0;
    *ds = v;
    *dv = a - moving * (lag.rolling_resistance_mps2 + lag.air_drag_per_m * v * v);
    *da = (u - a) / lag.actuator_lag_s;
  };
  for (auto _ : bench) {
    double* s = y.data();
    double* v = s + n;
    double* a = s + 2 * n;
    for (int step = 0; step < 10; ++step) {
      for (std::size_t i = 0; i < n; ++i) {
        double s1, v1, a1, s2, v2, a2, s3, v3, a3, s4, v4, a4;
        rhs(v[i], a[i], command[i], &s1, &v1, &a1);
        rhs(v[i] + 0.5 * h * v1, a[i] + 0.5 * h * a1, command[i], &s2, &v2, &a2);
        rhs(v[i] + 0.5 * h * v2, a[i] + 0.5 * h * a2, command[i], &s3, &v3, &a3);
        rhs(v[i] + h * v3, a[i] + h * a3, command[i], &s4, &v4, &a4);
        s[i] += h / 6.0 * (s1 + 2.0 * s2 + 2.0 * s3 + s4);
        const double vn = v[i] + h / 6.0 * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
        v[i] = vn < 0.0 ? 0.0 : vn;
        a[i] += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
      }
    }
    benchmark::DoNotOptimize(y.data());
  }
  bench.SetItemsProcessed(bench.iterations() * static_cast<std::int64_t>(n) * 10);
}
BENCHMARK(BM_HandFusedRk4Lagged)->Arg(1000);

}  // namespace
