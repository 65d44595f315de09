// The discrete safe speed of the IDM driver (kernel/src/drivers/drivers.hpp): trapezoid_stopping_distance is the
// distance of braking by d per step to rest, step by step; max_safe_speed_trapezoid is the largest speed whose
// step plus stopping distance fits the room (the next speed up by 1e-9 relative does not), and it never asks for
// more than d when the room is at least the current speed's stopping distance: the induction that makes the noisy
// IDM expert collision-free.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>

#include "drivers/drivers.hpp"

namespace {

constexpr double kDecel = 9.0;
constexpr double kTau = 1.0;

// Braking by d per step under the trapezoid update, summed step by step.
double stepwise_stopping_distance(double v) {
  double distance = 0.0;
  while (v > 0.0) {
    const double next = std::max(0.0, v - kDecel * kTau);
    distance += (v + next) * kTau / 2.0;
    v = next;
  }
  return distance;
}

// A deterministic stream of numbers in [0, 1).
double next_unit(std::uint64_t* state) {
  *state = *state * 6364136223846793005ull + 1442695040888963407ull;
  return static_cast<double>(*state >> 11) * 0x1p-53;
}

TEST(SafeSpeed, TheStoppingDistanceIsTheStepwiseSum) {
  for (double v = 0.0; v < 60.0; v += 0.173) {
    EXPECT_NEAR(kernel::trapezoid_stopping_distance(v, kDecel, kTau), stepwise_stopping_distance(v), 1e-9) << v;
    EXPECT_GE(kernel::trapezoid_stopping_distance(v, kDecel, kTau), v * v / (2.0 * kDecel) - 1e-12) << v;
  }
}

TEST(SafeSpeed, IsTheLargestSpeedThatFitsAndNeverAsksForMoreThanTheDeceleration) {
  std::uint64_t state = 7;
  for (int k = 0; k < 100000; ++k) {
    const double v0 = 40.0 * next_unit(&state);
    const double room = 300.0 * next_unit(&state);
    const double v1 = kernel::max_safe_speed_trapezoid(room, v0, kDecel, kTau);
    const auto used = [&](double v) { return kTau * (v0 + v) / 2.0 + stepwise_stopping_distance(v); };
    ASSERT_GE(v1, 0.0);
    if (v1 > 0.0) {
      EXPECT_LE(used(v1), room + 1e-9) << v0 << " " << room;
      EXPECT_GT(used(v1 * (1.0 + 1e-9) + 1e-12), room - 1e-9) << v0 << " " << room;
    }
    if (room >= stepwise_stopping_distance(v0)) {
      EXPECT_GE(v1, std::max(0.0, v0 - kDecel * kTau) - 1e-9) << v0 << " " << room;
    }
  }
}

}  // namespace
