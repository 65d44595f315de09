// Tests for hal/fatal: IMIN_ASSERT stops the program with a message naming the file, line and condition,
// in every build type, and does nothing when the condition holds.
#include "hal/fatal.hpp"

#include <gtest/gtest.h>

namespace {

TEST(HalFatalDeathTest, FailedAssertionNamesFileLineAndCondition) {
  const int vehicles = 3;
  EXPECT_DEATH(IMIN_ASSERT(vehicles == 4, "capacity mismatch"),
               "imin: fatal: .*fatal_test\\.cpp:[0-9]+: assertion failed: vehicles == 4: capacity mismatch");
}

TEST(HalFatalDeathTest, FatalStopsWithTheGivenMessage) {
  EXPECT_DEATH(hal::fatal("model.cpp", 12, "arena exhausted"), "^imin: fatal: model\\.cpp:12: arena exhausted");
}

TEST(HalFatalDeathTest, PlatformExitUsesTheStatus) {
  EXPECT_EXIT(hal::platform_exit(7), testing::ExitedWithCode(7), "");
}

TEST(HalFatal, HoldingAssertionDoesNothing) {
  int evaluated = 0;
  IMIN_ASSERT(++evaluated == 1, "evaluated once");
  EXPECT_EQ(evaluated, 1);
}

}  // namespace
