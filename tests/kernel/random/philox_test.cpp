// Tests for kernel/random/philox: Random123's published known-answer vectors for Philox4x32-10.
#include "kernel/random/philox.hpp"

#include <gtest/gtest.h>

namespace {

using kernel::random::philox4x32_10;
using kernel::random::PhiloxCounter;
using kernel::random::PhiloxKey;

struct KnownAnswer {
  PhiloxCounter counter;
  PhiloxKey key;
  PhiloxCounter expected;
};

// Random123 tests/kat_vectors, the three "philox4x32 10" lines (counter, key, expected output).
constexpr KnownAnswer kRandom123Vectors[] = {
    {{0x00000000, 0x00000000, 0x00000000, 0x00000000},
     {0x00000000, 0x00000000},
     {0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8}},
    {{0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff},
     {0xffffffff, 0xffffffff},
     {0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd}},
    {{0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344},
     {0xa4093822, 0x299f31d0},
     {0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1}},
};

// The generator is constexpr, so the first vector is also checked by the compiler.
static_assert(philox4x32_10(kRandom123Vectors[0].counter, kRandom123Vectors[0].key) ==
              kRandom123Vectors[0].expected);

TEST(Philox4x32_10, MatchesRandom123KnownAnswers) {
  for (const KnownAnswer& vector : kRandom123Vectors) {
    EXPECT_EQ(philox4x32_10(vector.counter, vector.key), vector.expected);
  }
}

TEST(Philox4x32_10, EveryInputWordMatters) {
  const KnownAnswer& base = kRandom123Vectors[2];
  for (int word = 0; word < 4; ++word) {
    PhiloxCounter counter = base.counter;
    counter[static_cast<unsigned>(word)] ^= 1u;
    EXPECT_NE(philox4x32_10(counter, base.key), base.expected) << "counter word " << word;
  }
  for (int word = 0; word < 2; ++word) {
    PhiloxKey key = base.key;
    key[static_cast<unsigned>(word)] ^= 0x80000000u;
    EXPECT_NE(philox4x32_10(base.counter, key), base.expected) << "key word " << word;
  }
}

}  // namespace
