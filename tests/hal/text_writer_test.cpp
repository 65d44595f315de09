// TextWriter: strings, decimal and zero-padded hexadecimal integers into a fixed buffer, always NUL-terminated,
// truncated at the buffer's end, never allocating.
#include "hal/text_writer.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>

#include "support/allocation_counter.hpp"

namespace {

TEST(TextWriter, WritesTextDecimalAndHexadecimal) {
  char buffer[128];
  {
    imin_test::AllocationGuard guard("TextWriter");
    hal::TextWriter(buffer, sizeof buffer)
        .text("line ")
        .decimal(0)
        .text(" ")
        .decimal(-42)
        .text(" ")
        .decimal(std::numeric_limits<std::int64_t>::min())
        .text(" ")
        .hex(0xbeef, 8)
        .text(" ")
        .hex(0)
        .text(" ")
        .hex(std::numeric_limits<std::uint64_t>::max());
  }
  EXPECT_STREQ(buffer, "line 0 -42 -9223372036854775808 0000beef 0 ffffffffffffffff");
}

TEST(TextWriter, TruncatesAtTheEndOfItsBufferAndStaysTerminated) {
  char buffer[8] = "xxxxxxx";
  hal::TextWriter text(buffer, sizeof buffer);
  EXPECT_STREQ(buffer, "");
  text.text("abc").decimal(12345).text("never");
  EXPECT_EQ(std::string(buffer), "abc1234");
  EXPECT_EQ(text.length(), 7u);
}

}  // namespace
