#include "io/atomic_file.hpp"

#include <filesystem>
#include <stdexcept>

#include "hal/file.hpp"

namespace imin_app {

void write_file_or_throw(const std::string& path, const std::string& bytes) {
  const hal::FileResult result = hal::write_file_atomically(path.c_str(), bytes.data(), bytes.size());
  if (!result.ok) throw std::runtime_error(path + ": cannot write: " + result.reason);
}

void create_parent_folder(const std::string& path) {
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (folder.empty()) return;
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw std::runtime_error(folder.string() + ": cannot create the output folder: " + error.message());
}

}  // namespace imin_app
