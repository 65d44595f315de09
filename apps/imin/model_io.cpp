#include "model_io.hpp"

#include "kernel/spec/cityflow_scenario.hpp"

namespace imin_app {

kernel::Expected<LoadedModelFile> load_model_file(const std::string& path) {
  kernel::Expected<std::string> text = kernel::spec::read_text_file(path);
  if (!text.ok()) return text.error();
  LoadedModelFile file;
  file.bytes.assign(text.value().begin(), text.value().end());
  file.storage.assign(file.bytes.size() / 4 + 1, 0);
  nn::ModelError error;
  if (!nn::read_model(file.bytes.data(), file.bytes.size(), file.storage.data(), file.storage.size() * 4,
                      &file.model, &error)) {
    return kernel::Error{path + ": " + error.message};
  }
  return file;
}

}  // namespace imin_app
