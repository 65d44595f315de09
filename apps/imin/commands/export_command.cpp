#include "commands/export_command.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <memory>

#include "commands/export_calibration.hpp"
#include "formats/c_header_export.hpp"
#include "formats/model_io.hpp"
#include "io/atomic_file.hpp"
#include "io/value_or_throw.hpp"
#include "learner/export/quantization_check.hpp"

namespace imin_app {
namespace {

struct ExportOptions {
  std::string model;
  std::string quantize = "none";
  std::string format = "c-header";
  std::string out;
  std::string prefix = "imin_policy";
  double max_action_error = 0.01;
  std::string calibrate_on;
};

}  // namespace

void add_export_command(CLI::App& app) {
  auto options = std::make_shared<ExportOptions>();
  CLI::App* command = app.add_subcommand("export", "Export a model as a C header of const arrays (float or quantized)");
  command->add_option("--model", options->model, "The .imn model")->required();
  command
      ->add_option("--quantize", options->quantize, "none, or int16 (per-layer formats); int8 is not a format of imin")
      ->default_str("none");
  command->add_option("--format", options->format, "c-header or imn")->default_str("c-header");
  command->add_option("--prefix", options->prefix, "Prefix of every C identifier")->default_str("imin_policy");
  command
      ->add_option("--max-action-error", options->max_action_error,
                   "int16: refuse when the action (0-1) differs from float32 by more than this on the feature box "
                   "(an interpolator: its outputs, as a fraction of their range)")
      ->default_str("0.01")
      ->check(CLI::NonNegativeNumber);
  command
      ->add_option("--calibrate-on", options->calibrate_on,
                   "int16: also choose the formats from what the model sees on this scenario (built-in name or file): "
                   "a policy's features in a run with the scenario's driver and in its own rollout, an interpolator's "
                   "inputs from a downsampled run")
      ->default_str("");
  command->add_option("--out", options->out, "Output file")->required();
  command->callback([options] {
    if (options->quantize != "none" && options->quantize != "int16") {
      throw std::runtime_error("--quantize " + options->quantize +
                               ": expected none or int16 (imin's fixed-point format is int16 with per-layer formats; "
                               "there is no int8 format)");
    }
    if (options->format != "c-header" && options->format != "imn") {
      throw std::runtime_error("--format " + options->format + ": expected c-header or imn");
    }
    const LoadedModelFile loaded = value_or_throw(load_model_file(options->model));
    const nn::Model& model = loaded.model;
    // Quantize a float model when asked; a fixed-point model is exported as it is.
    learner::QuantizedMlp quantized;
    nn::Model chosen = model;
    std::vector<std::uint8_t> bytes = loaded.bytes;
    if (options->quantize == "int16" && model.format == nn::NumberFormat::float32) {
      const nn::MlpF32 mlp = model.mlp_f32();
      std::vector<float> calibration;
      if (!options->calibrate_on.empty()) {
        calibration = value_or_throw(calibration_rows(options->calibrate_on, options->model, model), options->model);
        std::printf("calibration: %zu points from %s\n", calibration.size() / mlp.layers[0].inputs,
                    options->calibrate_on.c_str());
      }
      quantized = value_or_throw(learner::quantize_over_its_box(mlp, calibration), options->model);
      chosen.format = nn::NumberFormat::q16;
      std::vector<float> box = learner::input_box_points(mlp);
      const std::vector<double> bound = learner::pre_activation_bound(mlp, box);
      box.insert(box.end(), calibration.begin(), calibration.end());
      const std::vector<double> reach = learner::pre_activation_reach(mlp, box);
      for (std::uint32_t k = 0; k < model.layer_count; ++k) {
        const nn::DenseQ16& layer = quantized.layers[k];
        chosen.q16[k] = layer;
        const std::int32_t input_bound =
            k == 0 ? 32768 : nn::activation_output_bound(quantized.layers[k - 1].activation);
        std::printf(
            "layer %u: Q%d.%d inputs, Q%d.%d outputs (pre-activations reach %.3g on the box's %spoints, "
            "bounded by %.3g on the box), requantising shift %u, worst-case accumulator %lld of 2^31\n",
            k, 15 - layer.input_frac_bits, layer.input_frac_bits, 15 - layer.output_frac_bits, layer.output_frac_bits,
            reach[k], calibration.empty() ? "" : "and calibration ", bound[k], layer.shift,
            static_cast<long long>(nn::worst_case_accumulator(layer, input_bound)));
      }
      // Whether the int16 network still decides as the float one (learner/export/quantization_check.hpp).
      const learner::QuantizationCheck check = learner::check_quantization(model, chosen, quantized);
      if (check.policy) {
        const learner::QuantizationReport& report = check.report;
        std::printf(
            "action error of int16 against float32 over %zu points of the feature box: worst %.2e, mean "
            "%.2e; guaranteed bound %.2e; output pre-activations up to %.2f (Q%d.%d holds %.0f)\n",
            check.points, report.worst_action_error, report.mean_action_error, report.action_error_bound,
            report.layers.back().pre_activation_bound, 15 - report.layers.back().output_frac_bits,
            report.layers.back().output_frac_bits, std::ldexp(1.0, 15 - report.layers.back().output_frac_bits));
      }
      if (check.interpolator) {
        std::printf(
            "output error of int16 against float32 over %zu interpolator inputs: worst %.2e, mean %.2e (of the "
            "[-1, 1] range)\n",
            check.points, check.worst_output_error, check.mean_output_error);
      }
      value_or_throw(learner::accept_quantization(check, options->max_action_error, options->model));
      bytes.assign(nn::model_file_bytes(quantized.mlp()), 0);
      nn::write_model(quantized.mlp(), model.output_scale, bytes.data(), bytes.size());
    }
    if (options->format == "imn") {
      write_file_or_throw(options->out, std::string(bytes.begin(), bytes.end()));
    } else {
      write_file_or_throw(options->out, c_header(chosen, options->prefix));
    }
    std::printf("wrote %s (%s, %s)\n", options->out.c_str(), options->format.c_str(),
                chosen.format == nn::NumberFormat::q16 ? "int16 fixed point" : "float32");
  });
}

}  // namespace imin_app
