// Tests for hal/file (host backend): sizes and whole reads, clear reasons for missing files and directories,
// and atomic writes that replace a file whole and leave no temporary behind (nor one of a killed writer).
#include "hal/file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/test_files.hpp"

namespace {

class HalFile : public testing::Test {
 protected:
  std::string path(const char* name) const { return scratch_.file(name); }
  imin_test::ScratchFolder scratch_{"imin_hal_file"};
  const std::filesystem::path& folder_ = scratch_.path();
};

TEST_F(HalFile, ReadsAWholeFile) {
  std::ofstream(path("a.json")) << "{\"x\": 1}";
  std::size_t size = 0;
  ASSERT_TRUE(hal::file_size(path("a.json").c_str(), &size).ok);
  ASSERT_EQ(size, 8u);
  std::string buffer(size, '\0');
  ASSERT_TRUE(hal::read_file(path("a.json").c_str(), buffer.data(), size).ok);
  EXPECT_EQ(buffer, "{\"x\": 1}");
}

TEST_F(HalFile, NamesTheReasonForMissingFilesAndFolders) {
  std::size_t size = 0;
  const hal::FileResult missing = hal::file_size(path("absent.json").c_str(), &size);
  EXPECT_FALSE(missing.ok);
  EXPECT_STREQ(missing.reason, "no such file");
  const hal::FileResult folder = hal::file_size(folder_.string().c_str(), &size);
  EXPECT_FALSE(folder.ok);
  EXPECT_STREQ(folder.reason, "is a directory");
}

TEST_F(HalFile, ReadingASizeThatNoLongerHoldsFails) {
  std::ofstream(path("b.txt")) << "12345";
  char buffer[16];
  EXPECT_STREQ(hal::read_file(path("b.txt").c_str(), buffer, 9).reason, "file changed size while reading");
  EXPECT_STREQ(hal::read_file(path("b.txt").c_str(), buffer, 3).reason, "file changed size while reading");
}

TEST_F(HalFile, AtomicWriteReplacesTheFileWholeAndLeavesNoTemporary) {
  std::ofstream(path("out.csv")) << "old content that is longer than the new one\n";
  const std::string text = "vehicle_id,t_s\n0,1\n";
  ASSERT_TRUE(hal::write_file_atomically(path("out.csv").c_str(), text.data(), text.size()).ok);
  std::ifstream in(path("out.csv"));
  const std::string read_back((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(read_back, text);
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder_)) ++entries;
  EXPECT_EQ(entries, 1) << "a temporary file was left behind";
}

TEST_F(HalFile, AtomicWriteRemovesTheTemporariesOfKilledWritersOnly) {
  // A pid above the largest the kernel hands out (2^22) belongs to no process: a writer killed mid-write.
  std::ofstream(path("model.ckpt.tmp.4194305")) << "half a checkpoint";
  // The parent's pid is alive: its temporary may be a write in progress.
  const std::string live = "model.ckpt.tmp." + std::to_string(getppid());
  std::ofstream(path(live.c_str())) << "being written";
  std::ofstream(path("other.ckpt.tmp.4194305")) << "another file's";
  ASSERT_TRUE(hal::write_file_atomically(path("model.ckpt").c_str(), "new", 3).ok);
  EXPECT_FALSE(std::filesystem::exists(path("model.ckpt.tmp.4194305")));
  EXPECT_TRUE(std::filesystem::exists(path(live.c_str())));
  EXPECT_TRUE(std::filesystem::exists(path("other.ckpt.tmp.4194305")));
}

TEST_F(HalFile, AtomicWriteIntoAMissingFolderFailsCleanly) {
  const hal::FileResult result = hal::write_file_atomically(path("no/such/folder/out.csv").c_str(), "x", 1);
  EXPECT_FALSE(result.ok);
  EXPECT_STREQ(result.reason, "no such file");
}

TEST_F(HalFile, AtomicFileWriterPublishesItsPiecesOnlyAtCommit) {
  std::ofstream(path("dense.csv")) << "old\n";
  hal::AtomicFileWriter writer;
  ASSERT_TRUE(writer.open(path("dense.csv").c_str()).ok);
  EXPECT_FALSE(writer.open(path("dense.csv").c_str()).ok) << "a second open of an open writer";
  ASSERT_TRUE(writer.write("a,b\n", 4).ok);
  ASSERT_TRUE(writer.write("1,2\n", 4).ok);
  std::ifstream before(path("dense.csv"));
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(before)), std::istreambuf_iterator<char>()), "old\n");
  ASSERT_TRUE(writer.commit().ok);
  EXPECT_FALSE(writer.is_open());
  std::ifstream after(path("dense.csv"));
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(after)), std::istreambuf_iterator<char>()), "a,b\n1,2\n");
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder_)) ++entries;
  EXPECT_EQ(entries, 1) << "a temporary file was left behind";
}

TEST_F(HalFile, AnAbandonedAtomicFileWriterLeavesThePathAsItWas) {
  std::ofstream(path("dense.csv")) << "old\n";
  {
    hal::AtomicFileWriter writer;
    ASSERT_TRUE(writer.open(path("dense.csv").c_str()).ok);
    ASSERT_TRUE(writer.write("half", 4).ok);
  }  // destroyed without commit: an error or exception mid-run
  {
    hal::AtomicFileWriter writer;
    ASSERT_TRUE(writer.open(path("fresh.csv").c_str()).ok);
    writer.abandon();
    EXPECT_FALSE(writer.write("x", 1).ok);
    EXPECT_FALSE(writer.commit().ok);
  }
  std::ifstream in(path("dense.csv"));
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), "old\n");
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder_)) ++entries;
  EXPECT_EQ(entries, 1) << "a temporary was left behind, or fresh.csv appeared";
}

}  // namespace
