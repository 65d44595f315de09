// Tests for the golden-file helper: a match passes, a mismatch or a missing file fails with the first differing
// line and the replacement text, and only update mode writes (with a manifest).
#include "support/golden.hpp"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "support/test_files.hpp"

namespace {

class GoldenHelper : public testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(root_ / "case");
    std::ofstream(root_ / "case" / "out.txt") << "alpha\nbeta\n";
    // These tests exercise both modes themselves, whatever mode the suite runs in.
    const char* mode = std::getenv("IMIN_UPDATE_GOLDEN");
    saved_mode_ = mode ? mode : "";
    had_mode_ = mode != nullptr;
    ::unsetenv("IMIN_UPDATE_GOLDEN");
  }
  void TearDown() override {
    if (had_mode_) ::setenv("IMIN_UPDATE_GOLDEN", saved_mode_.c_str(), 1);
  }
  static std::string read(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

  imin_test::ScratchFolder scratch_{"imin_golden"};
  const std::filesystem::path& root_ = scratch_.path();
  std::string saved_mode_;
  bool had_mode_ = false;
};

TEST_F(GoldenHelper, MatchingOutputPasses) { imin_test::expect_matches_golden("case/out.txt", "alpha\nbeta\n", root_); }

TEST_F(GoldenHelper, MismatchNamesTheFirstDifferingLineAndPrintsTheReplacement) {
  const std::filesystem::path root = root_;
  EXPECT_NONFATAL_FAILURE(imin_test::expect_matches_golden("case/out.txt", "alpha\ngamma\n", root),
                          "first difference at line 2:\n  golden: beta\n  actual: gamma");
  EXPECT_NONFATAL_FAILURE(imin_test::expect_matches_golden("case/out.txt", "alpha\ngamma\n", root),
                          "New content:\nalpha\ngamma\n");
  EXPECT_NONFATAL_FAILURE(imin_test::expect_matches_golden("case/out.txt", "alpha\n", root),
                          "actual: <end of file>");
  EXPECT_EQ(read(root_ / "case" / "out.txt"), "alpha\nbeta\n") << "checking must never write";
}

TEST_F(GoldenHelper, MissingFileFailsAndSaysHowToCreateIt) {
  const std::filesystem::path root = root_;
  EXPECT_NONFATAL_FAILURE(imin_test::expect_matches_golden("case/new.txt", "x\n", root), "tools/regen-golden");
  EXPECT_FALSE(std::filesystem::exists(root_ / "case" / "new.txt"));
}

TEST_F(GoldenHelper, UpdateModeWritesTheFileAndItsManifest) {
  ::setenv("IMIN_UPDATE_GOLDEN", "1", 1);
  imin_test::expect_matches_golden("case/out.txt", "alpha\ngamma\n", root_);
  ::unsetenv("IMIN_UPDATE_GOLDEN");
  EXPECT_EQ(read(root_ / "case" / "out.txt"), "alpha\ngamma\n");
  const std::string manifest = read(root_ / "case" / "out.txt.manifest");
  EXPECT_NE(manifest.find("made by test: GoldenHelper.UpdateModeWritesTheFileAndItsManifest"), std::string::npos);
  EXPECT_NE(manifest.find("remake with: tools/regen-golden"), std::string::npos);
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(root_ / "case")) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"out.txt", "out.txt.manifest"})) << "a temporary file was left behind";
  imin_test::expect_matches_golden("case/out.txt", "alpha\ngamma\n", root_);
}

}  // namespace
