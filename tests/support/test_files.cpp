// Dataset reading and scratch folders for tests.
#include "test_files.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

namespace imin_test {

std::string read_data_file(const std::string& relative) {
  std::ifstream in(std::string(IMIN_SOURCE_DIR) + "/data/" + relative, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

ScratchFolder::ScratchFolder(const std::string& name)
    : path_(std::filesystem::path(testing::TempDir()) / (name + "_" + std::to_string(getpid()))) {
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

ScratchFolder::~ScratchFolder() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

}  // namespace imin_test
