#include "reader_probe.hpp"

#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "formats/expert_csv.hpp"
#include "formats/krauss_model_file.hpp"
#include "formats/model_io.hpp"
#include "formats/run_log.hpp"
#include "kernel/model_builder.hpp"
#include "kernel/spec/cityflow_flow.hpp"
#include "kernel/spec/cityflow_roadnet.hpp"
#include "kernel/spec/cityflow_scenario.hpp"
#include "kernel/spec/scenario_catalog.hpp"
#include "kernel/spec/signal_plan.hpp"
#include "learner/training/checkpoint.hpp"
#include "learner/training/train_log.hpp"
#include "nn/mlp.hpp"

namespace imin_fuzz {
namespace {

// The hangzhou_1x1 scenario of data/ (a signalised intersection with a signal plan), loaded once.
const kernel::spec::ScenarioSpec& hangzhou_1x1() {
  static const kernel::spec::ScenarioSpec scenario = [] {
    kernel::Expected<kernel::spec::ScenarioSpec> loaded = kernel::spec::load_scenario("hangzhou_1x1");
    if (!loaded.ok()) {
      std::fprintf(stderr, "reader_probe: cannot load hangzhou_1x1: %s\n", loaded.error().message.c_str());
      std::exit(2);
    }
    return std::move(loaded).value();
  }();
  return scenario;
}

// Its model with the cityflow driver over one hour, built once.
const kernel::Model& hangzhou_1x1_model() {
  static const kernel::Model model = [] {
    kernel::ModelOptions options;
    options.driver = kernel::DriverKind::cityflow;
    options.duration_ms = 3'600'000;
    kernel::Expected<kernel::Model> built = kernel::build_model(hangzhou_1x1(), options);
    if (!built.ok()) {
      std::fprintf(stderr, "reader_probe: cannot build hangzhou_1x1: %s\n", built.error().message.c_str());
      std::exit(2);
    }
    return std::move(built).value();
  }();
  return model;
}

// The outcome of a reader's Expected: accepted, or refused with a message that must be one line naming `file`
// (an empty `file`: the message names whatever file it is about, as the config's refusals of the files it names).
template <class T>
ProbeOutcome outcome_of(const kernel::Expected<T>& read, std::string_view file) {
  ProbeOutcome outcome;
  outcome.accepted = read.ok();
  if (outcome.accepted) return outcome;
  outcome.message = read.error().message;
  const std::string_view m = outcome.message;
  if (m.empty() || m.find('\n') != std::string_view::npos || m.substr(0, file.size()) != file) {
    outcome.violation =
        "unclear refusal (expected one line starting with '" + std::string(file) + "'): '" + outcome.message + "'";
  }
  return outcome;
}

// An accepted model must run: one row through every layer, so that sizes that pass the checks but lie about the
// storage are caught by AddressSanitizer.
void run_model_once(const nn::Model& model) {
  if (model.layer_count == 0) return;
  if (model.format == nn::NumberFormat::float32) {
    const nn::MlpF32 mlp = model.mlp_f32();
    std::vector<float> input(mlp.layers[0].inputs, 0.5f);
    std::vector<float> output(mlp.layers[mlp.layer_count - 1].outputs);
    std::vector<float> scratch(nn::scratch_elements(mlp, 1));
    nn::forward(mlp, input.data(), 1, output.data(), scratch.data());
  } else {
    const nn::MlpQ16 mlp = model.mlp_q16();
    std::vector<std::int16_t> input(mlp.layers[0].inputs, 2048);
    std::vector<std::int16_t> output(mlp.layers[mlp.layer_count - 1].outputs);
    std::vector<std::int16_t> scratch(nn::scratch_elements(mlp, 1));
    nn::forward(mlp, input.data(), 1, output.data(), scratch.data());
  }
}

}  // namespace

const std::vector<std::string>& reader_names() {
  static const std::vector<std::string> names = {"cityflow_config", "cityflow_roadnet",    "cityflow_flow",
                                                 "signal_plan",     "trajectory_csv",      "model_file",
                                                 "run_log",         "training_checkpoint", "krauss_model_file",
                                                 "train_log",       "model_file_body",     "training_checkpoint_body"};
  return names;
}

ProbeOutcome probe_reader(const std::string& reader, const std::uint8_t* data, std::size_t size) {
  // The *_body readers get the input with its trailing CRC-32 made right, so that mutations reach the checks
  // behind it (a fuzzer seldom guesses a CRC).
  if (reader == "model_file_body" || reader == "training_checkpoint_body") {
    std::vector<std::uint8_t> fixed(data, data + size);
    if (fixed.size() >= 4) {
      const std::uint32_t crc = nn::crc32(fixed.data(), fixed.size() - 4);
      for (int k = 0; k < 4; ++k) fixed[fixed.size() - 4 + k] = static_cast<std::uint8_t>(crc >> (8 * k));
    }
    return probe_reader(reader.substr(0, reader.size() - 5), fixed.data(), fixed.size());
  }
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (reader == "cityflow_roadnet")
    return outcome_of(kernel::spec::load_cityflow_roadnet(text, kInputName), kInputName);
  if (reader == "cityflow_flow") {
    return outcome_of(kernel::spec::load_cityflow_flow(text, kInputName, hangzhou_1x1().network), kInputName);
  }
  if (reader == "signal_plan") {
    return outcome_of(kernel::spec::load_signal_plan(text, kInputName, hangzhou_1x1().network), kInputName);
  }
  if (reader == "cityflow_config") {
    static const std::string config_path = kernel::spec::data_directory() + "/cityflow_example_1x1/" + kInputName;
    return outcome_of(kernel::spec::parse_cityflow_scenario(text, config_path), "");
  }
  if (reader == "trajectory_csv") {
    return outcome_of(imin_app::parse_expert_csv(text, kInputName, hangzhou_1x1_model()), kInputName);
  }
  if (reader == "model_file") {
    const auto loaded = imin_app::parse_model_file(std::vector<std::uint8_t>(data, data + size), kInputName);
    if (loaded.ok()) run_model_once(loaded.value().model);
    return outcome_of(loaded, kInputName);
  }
  if (reader == "run_log") {
    const auto parsed = imin_app::parse_run_log(text, kInputName);
    ProbeOutcome outcome = outcome_of(parsed, kInputName);
    if (parsed.ok()) {
      const std::string again = imin_app::format_run_log(parsed.value());
      const auto reparsed = imin_app::parse_run_log(again, kInputName);
      if (!reparsed.ok() || imin_app::format_run_log(reparsed.value()) != again) {
        outcome.violation = "an accepted run.log does not write back to a log that reads the same";
      }
    }
    return outcome;
  }
  if (reader == "training_checkpoint") {
    const auto decoded = learner::decode_checkpoint(data, size);
    ProbeOutcome outcome = outcome_of(decoded, "");
    if (decoded.ok() && learner::encode_checkpoint(decoded.value()) != std::vector<std::uint8_t>(data, data + size)) {
      outcome.violation = "an accepted checkpoint does not encode back to its bytes";
    }
    return outcome;
  }
  if (reader == "krauss_model_file") {
    return outcome_of(imin_app::parse_krauss_model_file(text, kInputName), kInputName);
  }
  if (reader == "train_log") {
    const auto parsed = learner::parse_train_log(text, kInputName);
    ProbeOutcome outcome = outcome_of(parsed, kInputName);
    if (parsed.ok()) {
      const std::string again = learner::format_train_log(parsed.value());
      const auto reparsed = learner::parse_train_log(again, kInputName);
      if (!reparsed.ok() || learner::format_train_log(reparsed.value()) != again) {
        outcome.violation = "an accepted train.log does not write back to a log that reads the same";
      }
    }
    return outcome;
  }
  ProbeOutcome unknown;
  unknown.violation = "unknown reader '" + reader + "'";
  return unknown;
}

}  // namespace imin_fuzz
