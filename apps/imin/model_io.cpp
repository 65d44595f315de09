#include "model_io.hpp"

#include <utility>

#include "kernel/spec/cityflow_scenario.hpp"

namespace imin_app {

kernel::Expected<LoadedModelFile> load_model_file(const std::string& path) {
  kernel::Expected<std::string> text = kernel::spec::read_text_file(path);
  if (!text.ok()) return text.error();
  return parse_model_file(std::vector<std::uint8_t>(text.value().begin(), text.value().end()), path);
}

kernel::Expected<LoadedModelFile> parse_model_file(std::vector<std::uint8_t> bytes, const std::string& path) {
  LoadedModelFile file;
  file.bytes = std::move(bytes);
  file.storage.assign(file.bytes.size() / 4 + 1, 0);
  nn::ModelError error;
  if (!nn::read_model(file.bytes.data(), file.bytes.size(), file.storage.data(), file.storage.size() * 4,
                      &file.model, &error)) {
    return kernel::Error{path + ": " + error.message};
  }
  return file;
}

}  // namespace imin_app
