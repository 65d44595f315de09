// Tests for kernel/random/samplers: the first four raw moments of every sampler over 1e6 draws lie within five
// standard errors of the truth, the supports are right, and the sampler streams are frozen by a golden file.
#include "kernel/random/samplers.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "support/golden.hpp"

namespace {

using kernel::random::RandomStream;

constexpr int kDraws = 1'000'000;
constexpr double kStandardErrors = 5.0;

// Raw moments E[X^m] for m = 0..8 of the distribution under test.
using RawMoments = std::array<double, 9>;

// Checks sample raw moments m = 1..4 against `truth`; the standard error of the m-th uses the true 2m-th moment.
void expect_moments_match(const char* name, const std::function<double(RandomStream&)>& draw,
                          const RawMoments& truth, std::uint64_t stream_id) {
  RandomStream stream(12345, stream_id);
  std::array<double, 5> sums{};
  for (int i = 0; i < kDraws; ++i) {
    const double x = draw(stream);
    double power = 1.0;
    for (int m = 1; m <= 4; ++m) {
      power *= x;
      sums[static_cast<unsigned>(m)] += power;
    }
  }
  for (unsigned m = 1; m <= 4; ++m) {
    const double sample = sums[m] / kDraws;
    const double variance = truth[2 * m] - truth[m] * truth[m];
    const double standard_error = std::sqrt(variance / kDraws);
    EXPECT_LE(std::fabs(sample - truth[m]), kStandardErrors * standard_error)
        << name << ": raw moment " << m << " sample " << sample << " truth " << truth[m] << " ("
        << (sample - truth[m]) / standard_error << " standard errors)";
  }
}

RawMoments gamma_moments(double shape) {
  RawMoments moments{1.0};
  for (unsigned m = 1; m < moments.size(); ++m) moments[m] = moments[m - 1] * (shape + (m - 1));
  return moments;
}

RawMoments beta_moments(double a, double b) {
  RawMoments moments{1.0};
  for (unsigned m = 1; m < moments.size(); ++m) moments[m] = moments[m - 1] * (a + (m - 1)) / (a + b + (m - 1));
  return moments;
}

TEST(Samplers, UniformMoments) {
  RawMoments truth{};
  for (unsigned m = 0; m < truth.size(); ++m) truth[m] = 1.0 / (m + 1);
  expect_moments_match("uniform01", kernel::random::uniform01, truth, 1);
  expect_moments_match("uniform_open01", kernel::random::uniform_open01, truth, 2);
}

TEST(Samplers, StandardNormalMoments) {
  expect_moments_match("standard_normal", kernel::random::standard_normal, {1, 0, 1, 0, 3, 0, 15, 0, 105}, 3);
}

TEST(Samplers, GammaMoments) {
  std::uint64_t stream_id = 10;
  for (double shape : {0.3, 0.9, 1.0, 4.5, 30.0}) {
    const std::string name = "Gamma(" + std::to_string(shape) + ")";
    expect_moments_match(name.c_str(), [shape](RandomStream& s) { return kernel::random::gamma_variate(s, shape); },
                         gamma_moments(shape), stream_id++);
  }
}

TEST(Samplers, BetaMoments) {
  std::uint64_t stream_id = 20;
  for (const auto& [a, b] : {std::pair{0.5, 0.5}, {1.0, 1.0}, {5.0, 2.0}, {2.0, 30.0}, {0.2, 3.0}}) {
    const std::string name = "Beta(" + std::to_string(a) + ", " + std::to_string(b) + ")";
    expect_moments_match(name.c_str(), [a, b](RandomStream& s) { return kernel::random::beta_variate(s, a, b); },
                         beta_moments(a, b), stream_id++);
  }
}

TEST(Samplers, LogGammaVariateIsTheLogarithmOfTheSameDraw) {
  for (double shape : {0.3, 1.0, 7.5}) {
    RandomStream a(5, 5);
    RandomStream b(5, 5);
    for (int i = 0; i < 1000; ++i) {
      const double value = kernel::random::gamma_variate(a, shape);
      const double log_value = kernel::random::log_gamma_variate(b, shape);
      EXPECT_NEAR(std::log(value), log_value, 1e-12 * std::max(1.0, std::fabs(log_value))) << shape;
    }
    EXPECT_EQ(a.counter(), b.counter()) << "both forms must consume the same draws";
  }
}

TEST(Samplers, SupportsAreRespected) {
  RandomStream stream(99, 0);
  for (int i = 0; i < 100'000; ++i) {
    const double u = kernel::random::uniform01(stream);
    ASSERT_TRUE(u >= 0.0 && u < 1.0) << u;
    const double open = kernel::random::uniform_open01(stream);
    ASSERT_TRUE(open > 0.0 && open < 1.0) << open;
    const double g = kernel::random::gamma_variate(stream, 0.05);
    ASSERT_TRUE(g >= 0.0 && std::isfinite(g)) << g;
    // Tiny shapes drive both Gamma variates below the smallest double; the Beta must still be a number in [0, 1].
    const double beta = kernel::random::beta_variate(stream, 0.01, 0.01);
    ASSERT_TRUE(beta >= 0.0 && beta <= 1.0) << beta;
  }
}

// Freezes the sampler streams: the policy's Beta samples and the drivers' noise depend on them.
TEST(Samplers, FirstDrawsMatchTheGoldenFile) {
  std::string text = "# first 8 draws of each sampler from RandomStream(2026, s), printed with %.17g\n";
  const std::pair<const char*, std::function<double(RandomStream&)>> samplers[] = {
      {"uniform01", kernel::random::uniform01},
      {"uniform_open01", kernel::random::uniform_open01},
      {"standard_normal", kernel::random::standard_normal},
      {"gamma_variate(0.3)", [](RandomStream& s) { return kernel::random::gamma_variate(s, 0.3); }},
      {"gamma_variate(4.5)", [](RandomStream& s) { return kernel::random::gamma_variate(s, 4.5); }},
      {"beta_variate(0.5, 0.5)", [](RandomStream& s) { return kernel::random::beta_variate(s, 0.5, 0.5); }},
      {"beta_variate(5, 2)", [](RandomStream& s) { return kernel::random::beta_variate(s, 5.0, 2.0); }},
  };
  std::uint64_t stream_id = 0;
  for (const auto& [name, draw] : samplers) {
    RandomStream stream(2026, stream_id++);
    text += std::string(name) + "\n";
    for (int i = 0; i < 8; ++i) {
      char line[40];
      std::snprintf(line, sizeof line, "%.17g\n", draw(stream));
      text += line;
    }
    text += "draws used: " + std::to_string(stream.counter()) + "\n";
  }
  imin_test::expect_matches_golden("random/sampler_first_draws.txt", text);
}

}  // namespace
