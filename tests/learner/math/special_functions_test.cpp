// Tests for learner/special_functions: log-gamma, digamma and trigamma against mpmath and against their
// recurrences, to 1e-12 relative (or 1e-14 absolute where the function has a zero).
#include "learner/math/special_functions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "kernel/random/random_stream.hpp"
#include "kernel/random/samplers.hpp"

namespace {

constexpr double kRelativeTolerance = 1e-12;
constexpr double kAbsoluteToleranceNearZero = 1e-14;

// The accuracy contract: relative 1e-12, relaxed to absolute 1e-14 where the true value is near zero.
::testing::AssertionResult within_contract(double computed, double truth) {
  const double error = std::fabs(computed - truth);
  if (error <= kRelativeTolerance * std::fabs(truth) || error <= kAbsoluteToleranceNearZero) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "computed " << computed << " truth " << truth << " relative error "
                                       << error / std::fabs(truth);
}

struct ReferenceRow {
  double x, log_gamma, digamma, trigamma;
};

std::vector<ReferenceRow> load_reference() {
  std::ifstream in(std::string(IMIN_SOURCE_DIR) + "/fixtures/special_functions/reference.csv");
  std::vector<ReferenceRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'x') continue;
    std::istringstream fields(line);
    ReferenceRow row{};
    char comma = 0;
    fields >> row.x >> comma >> row.log_gamma >> comma >> row.digamma >> comma >> row.trigamma;
    rows.push_back(row);
  }
  return rows;
}

TEST(SpecialFunctions, KnownValuesNamedByTheDesign) {
  const double euler_gamma = 0.5772156649015329;
  const double pi_squared = std::numbers::pi * std::numbers::pi;
  EXPECT_TRUE(within_contract(learner::digamma(1.0), -euler_gamma));
  EXPECT_TRUE(within_contract(learner::trigamma(1.0), pi_squared / 6.0));
  EXPECT_TRUE(within_contract(learner::trigamma(0.5), pi_squared / 2.0));
  EXPECT_TRUE(within_contract(learner::digamma(0.5), -euler_gamma - 2.0 * std::numbers::ln2));
  // mpmath.digamma at 50 digits.
  EXPECT_TRUE(within_contract(learner::digamma(1e-3), -1000.5755719318102797));
  EXPECT_TRUE(within_contract(learner::digamma(1e6), 13.815510057964190771));
  EXPECT_TRUE(within_contract(learner::log_gamma(0.5), 0.5 * std::log(std::numbers::pi)));
  EXPECT_EQ(learner::log_gamma(1.0), 0.0);
  EXPECT_EQ(learner::log_gamma(2.0), 0.0);
  EXPECT_TRUE(within_contract(learner::log_gamma(10.0), std::log(362880.0)));
  // mpmath.loggamma(171.5).
  EXPECT_TRUE(within_contract(learner::log_gamma(171.5), 709.14316303092824227));
}

TEST(SpecialFunctions, MatchMpmathOverTheWholeRange) {
  const std::vector<ReferenceRow> rows = load_reference();
  ASSERT_GE(rows.size(), 400u) << "fixtures/special_functions/reference.csv is missing or short";
  for (const ReferenceRow& row : rows) {
    EXPECT_TRUE(within_contract(learner::log_gamma(row.x), row.log_gamma)) << "log_gamma at x = " << row.x;
    EXPECT_TRUE(within_contract(learner::digamma(row.x), row.digamma)) << "digamma at x = " << row.x;
    EXPECT_TRUE(within_contract(learner::trigamma(row.x), row.trigamma)) << "trigamma at x = " << row.x;
  }
}

TEST(SpecialFunctions, RecurrencesHoldAtTenThousandRandomPoints) {
  kernel::random::RandomStream stream(20261213, 7);
  for (int i = 0; i < 10'000; ++i) {
    // Log-uniform on [1e-3, 1e6].
    const double x = std::pow(10.0, -3.0 + 9.0 * kernel::random::uniform01(stream));
    // Each side may carry the contract's relative error of its largest term.
    const double lg_scale =
        std::fabs(learner::log_gamma(x + 1.0)) + std::fabs(learner::log_gamma(x)) + std::fabs(std::log(x));
    EXPECT_NEAR(learner::log_gamma(x + 1.0), learner::log_gamma(x) + std::log(x),
                kRelativeTolerance * lg_scale + kAbsoluteToleranceNearZero)
        << "log Gamma(x + 1) = log Gamma(x) + log x at x = " << x;
    const double dg_scale = std::fabs(learner::digamma(x + 1.0)) + std::fabs(learner::digamma(x)) + 1.0 / x;
    EXPECT_NEAR(learner::digamma(x + 1.0), learner::digamma(x) + 1.0 / x,
                kRelativeTolerance * dg_scale + kAbsoluteToleranceNearZero)
        << "psi(x + 1) = psi(x) + 1/x at x = " << x;
    const double tg_scale = learner::trigamma(x + 1.0) + learner::trigamma(x) + 1.0 / (x * x);
    EXPECT_NEAR(learner::trigamma(x + 1.0), learner::trigamma(x) - 1.0 / (x * x), kRelativeTolerance * tg_scale)
        << "psi_1(x + 1) = psi_1(x) - 1/x^2 at x = " << x;
  }
}

TEST(SpecialFunctions, OutsideTheDomainGivesNaNAndInfinityHasItsLimit) {
  for (double bad : {0.0, -1.0, -0.5, std::nan("")}) {
    EXPECT_TRUE(std::isnan(learner::log_gamma(bad))) << bad;
    EXPECT_TRUE(std::isnan(learner::digamma(bad))) << bad;
    EXPECT_TRUE(std::isnan(learner::trigamma(bad))) << bad;
  }
  const double infinity = std::numeric_limits<double>::infinity();
  EXPECT_EQ(learner::log_gamma(infinity), infinity);
  EXPECT_EQ(learner::digamma(infinity), infinity);
  EXPECT_EQ(learner::trigamma(infinity), 0.0);
}

}  // namespace
