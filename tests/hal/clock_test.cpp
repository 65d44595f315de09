// Tests for hal/clock: the monotonic clock never goes back and does advance.
#include "hal/clock.hpp"

#include <gtest/gtest.h>
#include <time.h>

namespace {

TEST(HalClock, NeverDecreases) {
  std::uint64_t previous = hal::monotonic_ns();
  for (int i = 0; i < 100'000; ++i) {
    const std::uint64_t now = hal::monotonic_ns();
    ASSERT_GE(now, previous);
    previous = now;
  }
}

TEST(HalClock, AdvancesAtLeastAsMuchAsASleep) {
  const std::uint64_t before = hal::monotonic_ns();
  const timespec two_milliseconds{0, 2'000'000};
  nanosleep(&two_milliseconds, nullptr);
  EXPECT_GE(hal::monotonic_ns() - before, 2'000'000u);
}

}  // namespace
