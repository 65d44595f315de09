#include "export_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>

#include "c_header_export.hpp"
#include "hal/file.hpp"
#include "kernel/observation_features.hpp"
#include "learner/data/interpolation_set.hpp"
#include "learner/data/interpolator_pretraining.hpp"
#include "kernel/random/random_stream.hpp"
#include "kernel/random/samplers.hpp"
#include "learner/export/quantizer.hpp"
#include "model_io.hpp"

namespace imin_app {
namespace {

struct ExportOptions {
  std::string model;
  std::string quantize = "none";
  std::string format = "c-header";
  std::string out;
  std::string prefix = "imin_policy";
  double max_action_error = 0.01;
};

// Points of the box every policy feature can span (kernel/observation_features.hpp): interval 0.1-1 s, speeds and
// limits 0-30 m/s, distances 0-1000 m, flags 0-1; its two extreme corners first, then `count` uniform points from
// a fixed stream, as rows of kFeatureCount.
std::vector<float> feature_box_points(std::size_t count) {
  constexpr int n = kernel::kFeatureCount;
  const float lo[n] = {0.1f, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  const float hi[n] = {1.0f, 1.5f, 1, 1.5f, 1, 1, 1, 1, 1, 1.5f, 1};
  std::vector<float> rows(lo, lo + n);
  rows.insert(rows.end(), hi, hi + n);
  kernel::random::RandomStream random(0x6578706f7274ull, 1);  // "export"
  for (std::size_t r = 0; r < count; ++r) {
    for (int i = 0; i < n; ++i) {
      rows.push_back(lo[i] + static_cast<float>(kernel::random::uniform01(random)) * (hi[i] - lo[i]));
    }
  }
  return rows;
}

// Inputs an interpolator can see (learner/interpolation_set.hpp), one column each: anchors anywhere in [-1, 1], the
// time since the first sighting in [0, 1] (100 s) and, with the gap as an input, a gap at least that long.
Eigen::MatrixXd interpolator_box_points(std::uint32_t inputs, std::size_t count) {
  constexpr int k = learner::kDrivingPointSize;
  Eigen::MatrixXd x(inputs, static_cast<Eigen::Index>(count));
  kernel::random::RandomStream random(0x6578706f7274ull, 2);
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    for (int i = 0; i < 2 * k; ++i) x(i, c) = -1.0 + 2.0 * kernel::random::uniform01(random);
    x(2 * k, c) = kernel::random::uniform01(random);
    if (inputs > 2 * k + 1) x(2 * k + 1, c) = x(2 * k, c) + (1.0 - x(2 * k, c)) * kernel::random::uniform01(random);
  }
  return x;
}

void write_or_throw(const std::string& path, const std::string& text) {
  const hal::FileResult result = hal::write_file_atomically(path.c_str(), text.data(), text.size());
  if (!result.ok) throw std::runtime_error(path + ": cannot write: " + result.reason);
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* command = app.add_subcommand("export", "Export a model as a C header of const arrays (float or quantized)");
  command->add_option("--model", options->model, "The .imn model")->required();
  command->add_option("--quantize", options->quantize, "none, or int16 (Q3.12); int8 is not a format of imin")
      ->default_str("none");
  command->add_option("--format", options->format, "c-header or imn")->default_str("c-header");
  command->add_option("--prefix", options->prefix, "Prefix of every C identifier")->default_str("imin_policy");
  command->add_option("--max-action-error", options->max_action_error,
                      "int16: refuse when the action (0-1) differs from float32 by more than this on the feature box "
                      "(an interpolator: its outputs, as a fraction of their range)")
      ->default_str("0.01")->check(CLI::NonNegativeNumber);
  command->add_option("--out", options->out, "Output file")->required();
  command->callback([options] {
    if (options->quantize != "none" && options->quantize != "int16") {
      throw std::runtime_error("--quantize " + options->quantize +
                               ": expected none or int16 (imin's fixed-point format is int16 with Q3.12 activations; "
                               "there is no int8 format)");
    }
    if (options->format != "c-header" && options->format != "imn") {
      throw std::runtime_error("--format " + options->format + ": expected c-header or imn");
    }
    kernel::Expected<LoadedModelFile> loaded = load_model_file(options->model);
    if (!loaded.ok()) throw std::runtime_error(loaded.error().message);
    const nn::Model& model = loaded.value().model;
    // Quantize a float model when asked; a fixed-point model is exported as it is.
    learner::QuantizedMlp quantized;
    nn::Model chosen = model;
    std::vector<std::uint8_t> bytes = loaded.value().bytes;
    if (options->quantize == "int16" && model.format == nn::NumberFormat::float32) {
      kernel::Expected<learner::QuantizedMlp> fitted = learner::quantize(model.mlp_f32());
      if (!fitted.ok()) throw std::runtime_error(fitted.error().within(options->model).message);
      quantized = std::move(fitted).value();
      chosen.format = nn::NumberFormat::q16;
      for (std::uint32_t k = 0; k < model.layer_count; ++k) {
        chosen.q16[k] = quantized.layers[k];
        std::printf("layer %u: weights x 2^-%u, worst-case accumulator %lld of 2^31\n", k,
                    quantized.layers[k].weight_frac_bits,
                    static_cast<long long>(nn::worst_case_accumulator(quantized.layers[k])));
      }
      // Whether the int16 network still decides as the float one: Q3.12 saturates at +-8, so a trained policy
      // whose Beta heads reach beyond it loses its action (both heads clip, the mean goes to 0.5).
      if (model.mlp_f32().layers[0].inputs == static_cast<std::uint32_t>(kernel::kFeatureCount)) {
        constexpr std::size_t kPoints = 2000;
        const learner::QuantizationReport report =
            learner::report_quantization(model.mlp_f32(), quantized, feature_box_points(kPoints));
        const learner::LayerQuantization& last = report.layers.back();
        std::printf("action error of int16 against float32 over %zu points of the feature box: worst %.2e, mean "
                    "%.2e; guaranteed bound %.2e; output pre-activations up to %.2f (Q3.12 holds 8)\n",
                    kPoints + 2, report.worst_action_error, report.mean_action_error, report.action_error_bound,
                    last.pre_activation_bound);
        if (!(report.worst_action_error <= options->max_action_error)) {
          char why[400];
          std::snprintf(why, sizeof why,
                        "%s: --quantize int16: the int16 action differs from the float32 action by up to %.3f (of 1) "
                        "on the feature box, above --max-action-error %g; the output layer's pre-activations are bounded by "
                        "%.2f there (Q3.12 saturates at 8); keep float32 (--quantize none) or raise --max-action-error",
                        options->model.c_str(), report.worst_action_error, options->max_action_error,
                        last.pre_activation_bound);
          throw std::runtime_error(why);
        }
      }
      const std::uint32_t inputs = model.mlp_f32().layers[0].inputs;
      const std::uint32_t outputs = model.mlp_f32().layers[model.layer_count - 1].outputs;
      if ((inputs == static_cast<std::uint32_t>(learner::interpolator_input_size(false)) ||
           inputs == static_cast<std::uint32_t>(learner::interpolator_input_size(true))) &&
          outputs == static_cast<std::uint32_t>(learner::kDrivingPointSize)) {
        // An interpolator: its outputs are normalised driving points in [-1, 1]; the error is a fraction of that range.
        constexpr std::size_t kPoints = 2000;
        const Eigen::MatrixXd x = interpolator_box_points(inputs, kPoints);
        const Eigen::MatrixXd error = (learner::run_interpolator(chosen, x) - learner::run_interpolator(model, x)).cwiseAbs() / 2.0;
        std::printf("output error of int16 against float32 over %zu interpolator inputs: worst %.2e, mean %.2e (of the "
                    "[-1, 1] range)\n", kPoints, error.maxCoeff(), error.mean());
        if (!(error.maxCoeff() <= options->max_action_error)) {
          char why[300];
          std::snprintf(why, sizeof why,
                        "%s: --quantize int16: the int16 interpolator's outputs differ from float32 by up to %.3f of their "
                        "range, above --max-action-error %g; keep float32 (--quantize none) or raise --max-action-error",
                        options->model.c_str(), error.maxCoeff(), options->max_action_error);
          throw std::runtime_error(why);
        }
      }
      bytes.assign(nn::model_file_bytes(quantized.mlp()), 0);
      nn::write_model(quantized.mlp(), model.output_scale, bytes.data(), bytes.size());
    }
    if (options->format == "imn") {
      write_or_throw(options->out, std::string(bytes.begin(), bytes.end()));
    } else {
      write_or_throw(options->out, c_header(chosen, options->prefix));
    }
    std::printf("wrote %s (%s, %s)\n", options->out.c_str(), options->format.c_str(),
                chosen.format == nn::NumberFormat::q16 ? "int16 fixed point" : "float32");
  });
}

}  // namespace imin_app
