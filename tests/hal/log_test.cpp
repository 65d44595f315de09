// Tests for hal/log: level names, formatting into the fixed buffer with truncation, and the host sink's lines.
#include "hal/log.hpp"

#include <gtest/gtest.h>

#include <string>

#include "support/allocation_counter.hpp"

namespace {

TEST(HalLog, LevelNames) {
  EXPECT_STREQ(hal::log_level_name(hal::LogLevel::debug), "debug");
  EXPECT_STREQ(hal::log_level_name(hal::LogLevel::info), "info");
  EXPECT_STREQ(hal::log_level_name(hal::LogLevel::warning), "warning");
  EXPECT_STREQ(hal::log_level_name(hal::LogLevel::error), "error");
}

TEST(HalLog, HostSinkWritesOneLinePerMessageToStandardError) {
  testing::internal::CaptureStderr();
  IMIN_LOG_INFO("spawned %d vehicles on lane %s", 22, "ring_0");
  IMIN_LOG_ERROR("no %s", "room");
  const std::string written = testing::internal::GetCapturedStderr();
  EXPECT_EQ(written, "imin [info] spawned 22 vehicles on lane ring_0\nimin [error] no room\n");
}

TEST(HalLog, LongMessagesAreTruncatedToTheLineBuffer) {
  const std::string long_text(1000, 'x');
  testing::internal::CaptureStderr();
  hal::log_format(hal::LogLevel::warning, "%s", long_text.c_str());
  const std::string written = testing::internal::GetCapturedStderr();
  EXPECT_EQ(written, "imin [warning] " + std::string(hal::kLogLineBytes - 1, 'x') + "\n");
}

TEST(HalLog, FormattingDoesNotAllocate) {
  // Redirect stderr's buffer first: the capture itself allocates, the logging must not.
  testing::internal::CaptureStderr();
  {
    imin_test::AllocationGuard guard("hal::log_format");
    hal::log_format(hal::LogLevel::debug, "step %d of %d, %.3f s", 7, 3600, 0.125);
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "imin [debug] step 7 of 3600, 0.125 s\n");
}

}  // namespace
