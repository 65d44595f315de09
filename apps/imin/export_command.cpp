#include "export_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>

#include "c_header_export.hpp"
#include "hal/file.hpp"
#include "learner/quantizer.hpp"
#include "model_io.hpp"

namespace imin_app {
namespace {

struct ExportOptions {
  std::string model;
  std::string quantize = "none";
  std::string format = "c-header";
  std::string out;
  std::string prefix = "imin_policy";
};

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
