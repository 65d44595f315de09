// Tests for kernel/canonical_hash: the hash depends on values and their order only, never on memory layout,
// every single-bit change is seen, and its outputs are frozen by a golden file.
#include "kernel/canonical_hash.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "support/golden.hpp"

namespace {

using kernel::CanonicalHasher;

std::uint64_t digest_of(std::initializer_list<std::uint64_t> words) {
  CanonicalHasher hasher;
  for (std::uint64_t word : words) hasher.add_u64(word);
  return hasher.digest();
}

TEST(CanonicalHash, BytesArePackedLittleEndianWhateverTheHost) {
  const unsigned char bytes[11] = {0x61, 0x62, 0x63, 0x64, 0x65, 0x66, 0x67, 0x68, 0x01, 0x02, 0x03};
  CanonicalHasher from_bytes;
  from_bytes.add_bytes(bytes, sizeof bytes);
  EXPECT_EQ(from_bytes.digest(), digest_of({11u, 0x6867666564636261u, 0x030201u}));
  EXPECT_EQ(from_bytes.word_count(), 3u);
}

TEST(CanonicalHash, IntegerWidthsExtendAsDocumented) {
  CanonicalHasher narrow;
  narrow.add_u32(0xFFFFFFFFu);
  narrow.add_i32(-1);
  EXPECT_EQ(narrow.digest(), digest_of({0xFFFFFFFFu, 0xFFFFFFFFFFFFFFFFu}));
}

TEST(CanonicalHash, FloatsHashByTheirBitPattern) {
  CanonicalHasher positive_zero;
  positive_zero.add_f64(0.0);
  CanonicalHasher negative_zero;
  negative_zero.add_f64(-0.0);
  EXPECT_NE(positive_zero.digest(), negative_zero.digest());
  CanonicalHasher one;
  one.add_f64(1.0);
  EXPECT_EQ(one.digest(), digest_of({0x3FF0000000000000u}));
  CanonicalHasher one_f32;
  one_f32.add_f32(1.0f);
  EXPECT_EQ(one_f32.digest(), digest_of({0x3F800000u}));
}

TEST(CanonicalHash, EverySingleBitFlipAndEverySwapChangesTheDigest) {
  const std::uint64_t words[4] = {0, 1, 0xDEADBEEFCAFEF00Du, 0x8000000000000000u};
  const std::uint64_t base = digest_of({words[0], words[1], words[2], words[3]});
  for (int position = 0; position < 4; ++position) {
    for (int bit = 0; bit < 64; ++bit) {
      std::uint64_t flipped[4];
      std::memcpy(flipped, words, sizeof words);
      flipped[position] ^= std::uint64_t{1} << bit;
      EXPECT_NE(digest_of({flipped[0], flipped[1], flipped[2], flipped[3]}), base)
          << "word " << position << " bit " << bit;
    }
  }
  EXPECT_NE(digest_of({words[1], words[0], words[2], words[3]}), base);
  // Length matters too: a trailing zero word is not the same as no word.
  EXPECT_NE(digest_of({0}), digest_of({}));
  EXPECT_NE(digest_of({0, 0}), digest_of({0}));
}

TEST(CanonicalHash, DigestDoesNotConsumeTheHasher) {
  CanonicalHasher hasher;
  hasher.add_u64(5);
  const std::uint64_t first = hasher.digest();
  EXPECT_EQ(hasher.digest(), first);
  hasher.add_u64(6);
  EXPECT_EQ(hasher.digest(), digest_of({5, 6}));
}

TEST(CanonicalHash, FormatsAsSixteenLowerCaseHexDigits) {
  char text[17];
  kernel::format_hash_hex(0x00000000000ABCDEu, text);
  EXPECT_STREQ(text, "00000000000abcde");
  kernel::format_hash_hex(0xFFFFFFFFFFFFFFFFu, text);
  EXPECT_STREQ(text, "ffffffffffffffff");
}

// Freezes the hash function: state hashes in run.log files and goldens depend on it.
TEST(CanonicalHash, KnownDigestsMatchTheGoldenFile) {
  std::string text = "# CanonicalHasher digests of fixed inputs\n";
  const auto add_line = [&text](const char* input, std::uint64_t digest) {
    char hex[17];
    kernel::format_hash_hex(digest, hex);
    text += std::string(input) + " " + hex + "\n";
  };
  add_line("empty", CanonicalHasher{}.digest());
  add_line("u64:0", digest_of({0}));
  add_line("u64:1,2,3", digest_of({1, 2, 3}));
  CanonicalHasher mixed;
  mixed.add_i64(-7);
  mixed.add_f64(3.25);
  mixed.add_f32(-0.5f);
  mixed.add_bytes("imin", 4);
  add_line("i64:-7,f64:3.25,f32:-0.5,bytes:imin", mixed.digest());
  imin_test::expect_matches_golden("hash/canonical_hash_known_digests.txt", text);
}

}  // namespace
