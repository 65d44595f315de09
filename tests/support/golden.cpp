// Golden-file comparison and the one sanctioned way of updating golden files.
#include "golden.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "hal/file.hpp"

namespace imin_test {
namespace {

bool read_file(const std::filesystem::path& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  out = buffer.str();
  return true;
}

// Creates the golden's folder if needed, then writes through the project's one atomic writer.
void write_golden(const std::filesystem::path& path, std::string_view text) {
  std::filesystem::create_directories(path.parent_path());
  const hal::FileResult result = hal::write_file_atomically(path.c_str(), text.data(), text.size());
  if (!result.ok) throw std::runtime_error("cannot write golden file " + path.string() + ": " + result.reason);
}

// 1-based number of the first line where the texts differ, with that line of each text.
std::string describe_first_difference(std::string_view expected, std::string_view actual) {
  std::size_t line = 1;
  std::size_t expected_start = 0;
  std::size_t actual_start = 0;
  for (;;) {
    const std::size_t expected_end = std::min(expected.find('\n', expected_start), expected.size());
    const std::size_t actual_end = std::min(actual.find('\n', actual_start), actual.size());
    const std::string_view expected_line = expected.substr(expected_start, expected_end - expected_start);
    const std::string_view actual_line = actual.substr(actual_start, actual_end - actual_start);
    const bool expected_done = expected_start >= expected.size();
    const bool actual_done = actual_start >= actual.size();
    if (expected_line != actual_line || expected_done != actual_done) {
      std::ostringstream out;
      out << "first difference at line " << line << ":\n  golden: "
          << (expected_done ? std::string("<end of file>") : std::string(expected_line))
          << "\n  actual: " << (actual_done ? std::string("<end of file>") : std::string(actual_line));
      return out.str();
    }
    if (expected_done && actual_done) return "the texts differ only in their final newline";
    expected_start = expected_end + 1;
    actual_start = actual_end + 1;
    ++line;
  }
}

std::string current_test_name() {
  const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
  if (info == nullptr) return "<outside a test>";
  return std::string(info->test_suite_name()) + "." + info->name();
}

}  // namespace

std::filesystem::path golden_root() { return std::filesystem::path(IMIN_SOURCE_DIR) / "fixtures" / "golden"; }

bool golden_update_requested() {
  const char* value = std::getenv("IMIN_UPDATE_GOLDEN");
  return value != nullptr && std::string_view(value) == "1";
}

void expect_matches_golden(std::string_view relative_path, std::string_view actual,
                           const std::filesystem::path& root) {
  const std::filesystem::path path = root / relative_path;
  if (golden_update_requested()) {
    write_golden(path, actual);
    write_golden(path.string() + ".manifest",
                          "golden: " + std::string(relative_path) + "\nmade by test: " + current_test_name() +
                              "\nremake with: tools/regen-golden (runs the test suite with IMIN_UPDATE_GOLDEN=1)\n");
    return;
  }
  std::string expected;
  if (!read_file(path, expected)) {
    ADD_FAILURE() << "golden file " << path << " is missing; if this output is right, create it with "
                  << "tools/regen-golden. Its content would be:\n"
                  << actual;
    return;
  }
  if (expected != actual) {
    ADD_FAILURE() << "output differs from golden file " << path << "\n"
                  << describe_first_difference(expected, actual)
                  << "\nIf the change is intended, run tools/regen-golden and say why in the commit. New content:\n"
                  << actual;
  }
}

}  // namespace imin_test
