#include "io/atomic_file.hpp"

#include <stdexcept>

#include "hal/file.hpp"

namespace imin_app {

void write_file_or_throw(const std::string& path, const std::string& bytes) {
  const hal::FileResult result = hal::write_file_atomically(path.c_str(), bytes.data(), bytes.size());
  if (!result.ok) throw std::runtime_error(path + ": cannot write: " + result.reason);
}

}  // namespace imin_app
