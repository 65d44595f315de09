#include "formats/model_io.hpp"

#include <utility>

#include "kernel/spec/cityflow_scenario.hpp"
#include "learner/nets/float_mlp.hpp"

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

std::string model_file_bytes(const learner::TrainableMlp& network, double output_scale) {
  const learner::FloatMlp f = learner::to_float_mlp(network);
  std::string bytes(nn::model_file_bytes(f.mlp()), '\0');
  nn::write_model(f.mlp(), static_cast<float>(output_scale), reinterpret_cast<std::uint8_t*>(bytes.data()), bytes.size());
  return bytes;
}

}  // namespace imin_app
