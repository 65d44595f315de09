// Files for tests: the bundled datasets under data/, and a scratch folder that is removed after the test.
#pragma once

#include <filesystem>
#include <string>

namespace imin_test {

// The text of `data/<relative>` in the source tree this test binary was built from (empty if it cannot be read).
std::string read_data_file(const std::string& relative);

// A fresh, empty folder under the test temporary directory, unique to this process; removed on destruction.
class ScratchFolder {
 public:
  explicit ScratchFolder(const std::string& name);
  ~ScratchFolder();
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  // The folder itself.
  const std::filesystem::path& path() const { return path_; }
  // A path inside the folder, as a string.
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace imin_test
