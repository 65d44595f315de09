// Tests for kernel/random/random_stream: the frozen mapping from (seed, stream, counter) to Philox blocks,
// restoring a stream from its counter, and independence of streams with different keys.
#include "kernel/random/random_stream.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "support/golden.hpp"

namespace {

using kernel::random::RandomStream;

TEST(RandomStream, DrawsAreTheHalvesOfConsecutivePhiloxBlocks) {
  const std::uint64_t seed = 0x299f31d0a4093822u;
  const std::uint64_t stream_id = 0x0370734413198a2eu;
  RandomStream stream(seed, stream_id);
  for (std::uint64_t block = 0; block < 8; ++block) {
    const auto words = kernel::random::philox4x32_10(
        {static_cast<std::uint32_t>(block), static_cast<std::uint32_t>(block >> 32),
         static_cast<std::uint32_t>(stream_id), static_cast<std::uint32_t>(stream_id >> 32)},
        {static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)});
    EXPECT_EQ(stream.next_u64(), words[0] | (static_cast<std::uint64_t>(words[1]) << 32)) << "block " << block;
    EXPECT_EQ(stream.next_u64(), words[2] | (static_cast<std::uint64_t>(words[3]) << 32)) << "block " << block;
  }
  EXPECT_EQ(stream.counter(), 16u);
}

TEST(RandomStream, RestoringFromTheCounterContinuesTheSameSequence) {
  RandomStream original(42, 3);
  std::vector<std::uint64_t> draws;
  for (int i = 0; i < 101; ++i) draws.push_back(original.next_u64());
  for (std::uint64_t start : {0u, 1u, 2u, 37u, 100u}) {
    RandomStream restored(42, 3, start);
    for (std::uint64_t i = start; i < draws.size(); ++i) {
      ASSERT_EQ(restored.next_u64(), draws[i]) << "restored at " << start << ", draw " << i;
    }
  }
  RandomStream copy = original;
  EXPECT_EQ(copy, original);
  EXPECT_EQ(copy.next_u64(), original.next_u64());
}

// No 64-bit value may repeat within or across streams whose (seed, stream) keys differ: for 3e6 truly random
// words the chance of any equal pair is about 2.4e-7, so a repeat means the streams overlap.
TEST(RandomStream, StreamsWithDifferentKeysShareNoOutputInAMillionDraws) {
  constexpr int kDraws = 1'000'000;
  const RandomStream keys[] = {RandomStream(1, 0), RandomStream(1, 1), RandomStream(2, 0)};
  std::vector<std::uint64_t> all;
  all.reserve(3 * kDraws);
  for (RandomStream stream : keys) {
    for (int i = 0; i < kDraws; ++i) all.push_back(stream.next_u64());
  }
  std::sort(all.begin(), all.end());
  EXPECT_EQ(std::adjacent_find(all.begin(), all.end()), all.end()) << "a 64-bit output repeats";
}

// Adjacent streams must not be correlated: the Pearson correlation of their uniforms stays within 5 / sqrt(n).
TEST(RandomStream, AdjacentStreamsAreUncorrelated) {
  constexpr int kDraws = 1'000'000;
  RandomStream a(7, 100);
  RandomStream b(7, 101);
  double sum_a = 0, sum_b = 0, sum_aa = 0, sum_bb = 0, sum_ab = 0;
  for (int i = 0; i < kDraws; ++i) {
    const double x = static_cast<double>(a.next_u64() >> 11) * 0x1.0p-53;
    const double y = static_cast<double>(b.next_u64() >> 11) * 0x1.0p-53;
    sum_a += x, sum_b += y, sum_aa += x * x, sum_bb += y * y, sum_ab += x * y;
  }
  const double n = kDraws;
  const double covariance = sum_ab / n - (sum_a / n) * (sum_b / n);
  const double correlation =
      covariance / std::sqrt((sum_aa / n - (sum_a / n) * (sum_a / n)) * (sum_bb / n - (sum_b / n) * (sum_b / n)));
  EXPECT_LT(std::fabs(correlation), 5.0 / std::sqrt(n));
}

// Freezes the mapping of draws to values: recorded runs and checkpoints depend on it.
TEST(RandomStream, FirstDrawsMatchTheGoldenFile) {
  std::string text = "# first 16 draws of RandomStream(seed, stream), hexadecimal\n";
  for (const auto& [seed, stream_id] : {std::pair<std::uint64_t, std::uint64_t>{0, 0}, {1, 0}, {1, 1},
                                        {0xFFFFFFFFFFFFFFFFu, 0xFFFFFFFFFFFFFFFFu}}) {
    RandomStream stream(seed, stream_id);
    char line[64];
    std::snprintf(line, sizeof line, "seed %llu stream %llu\n", static_cast<unsigned long long>(seed),
                  static_cast<unsigned long long>(stream_id));
    text += line;
    for (int i = 0; i < 16; ++i) {
      std::snprintf(line, sizeof line, "%016llx\n", static_cast<unsigned long long>(stream.next_u64()));
      text += line;
    }
  }
  imin_test::expect_matches_golden("random/random_stream_first_draws.txt", text);
}

}  // namespace
