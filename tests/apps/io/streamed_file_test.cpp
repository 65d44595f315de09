// StreamedFile: what is appended and reserved, across many buffer-fulls, is what the file holds after commit;
// before commit the path shows nothing, and a file dropped without commit leaves no trace.
#include "io/streamed_file.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "support/test_files.hpp"

namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(StreamedFile, HoldsEveryByteAppendedAcrossBufferFullsAfterCommit) {
  const imin_test::ScratchFolder folder("streamed_file");
  const std::string path = folder.file("dense.csv");
  std::string expected;
  {
    imin_app::StreamedFile file(path);
    // Rows through reserve/advance, with a long append now and then: about 3.5 buffers in all.
    for (int k = 0; expected.size() < 3 * imin_app::StreamedFile::kBufferBytes + 500000; ++k) {
      const std::string row = "row " + std::to_string(k) + ",1.25,road_0_1_0_0\n";
      char* at = file.reserve(row.size() + 24);
      std::memcpy(at, row.data(), row.size());
      file.advance(row.size());
      expected += row;
      if (k % 50000 == 0) {
        const std::string block(imin_app::StreamedFile::kBufferBytes + 17, static_cast<char>('a' + k % 26));
        file.append(block);
        expected += block;
      }
    }
    EXPECT_EQ(file.size(), expected.size());
    EXPECT_FALSE(std::filesystem::exists(path)) << "the file appeared before its commit";
    file.commit();
  }
  EXPECT_EQ(read_all(path), expected);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder.path()), std::filesystem::directory_iterator()),
            1);
}

TEST(StreamedFile, LeavesNothingWhenDroppedWithoutCommit) {
  const imin_test::ScratchFolder folder("streamed_file_dropped");
  {
    imin_app::StreamedFile file(folder.file("dense.csv"));
    file.append(std::string(3 * imin_app::StreamedFile::kBufferBytes, 'x'));
  }
  EXPECT_TRUE(std::filesystem::is_empty(folder.path()));
}

TEST(StreamedFile, RefusesAFolderThatIsNotThereInOneLine) {
  try {
    imin_app::StreamedFile file("/no/such/folder/dense.csv");
    FAIL() << "opened a file in a missing folder";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "/no/such/folder/dense.csv: cannot write: no such file");
  }
}

}  // namespace
