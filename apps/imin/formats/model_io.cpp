#include "formats/model_io.hpp"

#include <utility>

#include "formats/krauss_model_file.hpp"
#include "io/atomic_file.hpp"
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
  if (!nn::read_model(file.bytes.data(), file.bytes.size(), file.storage.data(), file.storage.size() * 4, &file.model,
                      &error)) {
    return kernel::Error{path + ": " + error.message};
  }
  return file;
}

std::string model_file_bytes(const learner::TrainableMlp& network, double output_scale) {
  const learner::FloatMlp f = learner::to_float_mlp(network);
  std::string bytes(nn::model_file_bytes(f.mlp()), '\0');
  nn::write_model(f.mlp(), static_cast<float>(output_scale), reinterpret_cast<std::uint8_t*>(bytes.data()),
                  bytes.size());
  return bytes;
}

std::string interpolator_model_path(const std::string& out) {
  const std::string stem =
      out.size() > 4 && out.compare(out.size() - 4, 4, ".imn") == 0 ? out.substr(0, out.size() - 4) : out;
  return stem + ".interpolator.imn";
}

std::string write_trained_result(const learner::TrainedResult& r, const std::string& out) {
  if (r.krauss) {
    write_file_or_throw(
        out, krauss_model_text({"krauss1998", {r.max_speed_mps, r.max_accel_mps2, r.max_decel_mps2}, r.loss}));
    return out;
  }
  std::string written;
  for (const learner::TrainedNetwork& n : r.networks) {
    const std::string path = n.role == "policy" ? out : interpolator_model_path(out);
    write_file_or_throw(path, model_file_bytes(n.network, n.output_scale));
    written += (written.empty() ? "" : " and ") + path;
  }
  return written;
}

}  // namespace imin_app
