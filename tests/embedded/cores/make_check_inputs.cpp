// Writes what the per-core check (model_check.c) runs for one model: `check_inputs.h`, the rows of inputs, and the
// host's outputs of nn/ for them (its reference FNV-1a). A policy (11 inputs, 2 outputs) gets 256 real
// observations (every 37th driving point of 600 s of the built-in intersection, CityFlow's driver) and 1,000 points
// of the feature box; an interpolator 1,000 points of its input box (learner/export/quantization_check.hpp's check
// streams, which the quantizer never saw). An int16 model's rows are in its input format and its reference is
// nn::forward (with the Beta mean for a policy); a float32 model's rows are floats and its reference
// nn::forward_reference.
// Usage: make_check_inputs <model.imn> <check_inputs.h>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "hal/file.hpp"
#include "kernel/model_builder.hpp"
#include "kernel/observation_features.hpp"
#include "kernel/simulator.hpp"
#include "kernel/spec/scenario_catalog.hpp"
#include "learner/data/feature_rows.hpp"
#include "learner/export/quantization_check.hpp"
#include "nn/beta_head.hpp"
#include "nn/model_file.hpp"

namespace {

constexpr std::size_t kRealRows = 256;
constexpr std::size_t kBoxRows = 1000;

std::vector<float> real_observations() {
  kernel::ModelOptions options;
  options.duration_ms = 600'000;
  options.driver = kernel::DriverKind::cityflow;
  const kernel::Model model = kernel::build_model(kernel::spec::load_scenario("intersection").value(), options).value();
  kernel::Simulator simulator(model);
  kernel::State state(model);
  learner::FeatureRows sampler(model, 37, kRealRows);
  for (int k = 0; k < 600 && sampler.rows() < kRealRows; ++k) simulator.step(state, &sampler);
  return sampler.features;
}

// FNV-1a over the four bytes of each value, low byte first (model_check.c computes the same).
struct Fnv {
  std::uint32_t hash = 2166136261u;
  void absorb(std::uint32_t v) {
    for (int b = 0; b < 4; ++b) {
      hash ^= (v >> (8 * b)) & 0xFFu;
      hash *= 16777619u;
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fputs("usage: make_check_inputs <model.imn> <check_inputs.h>\n", stderr);
    return 2;
  }
  std::vector<std::uint8_t> bytes;
  {
    std::FILE* f = std::fopen(argv[1], "rb");
    if (f == nullptr) {
      std::fprintf(stderr, "%s: cannot open\n", argv[1]);
      return 1;
    }
    for (int c = std::fgetc(f); c != EOF; c = std::fgetc(f)) bytes.push_back(static_cast<std::uint8_t>(c));
    std::fclose(f);
  }
  std::vector<std::uint32_t> storage(nn::model_storage_bytes(bytes.data(), bytes.size()) / 4 + 1);
  nn::Model model;
  nn::ModelError error;
  if (!nn::read_model(bytes.data(), bytes.size(), storage.data(), storage.size() * 4, &model, &error)) {
    std::fprintf(stderr, "%s: %s\n", argv[1], error.message);
    return 1;
  }
  const bool fixed = model.format == nn::NumberFormat::q16;
  const std::uint32_t inputs = fixed ? model.q16[0].inputs : model.f32[0].inputs;
  const std::uint32_t outputs =
      fixed ? model.q16[model.layer_count - 1].outputs : model.f32[model.layer_count - 1].outputs;
  const bool policy = inputs == static_cast<std::uint32_t>(kernel::kFeatureCount) && outputs == 2;
  std::vector<float> rows;
  if (policy) {
    rows = real_observations();
    const std::vector<float> box = learner::feature_box_points(kBoxRows);
    rows.insert(rows.end(), box.begin(), box.end());
  } else {
    const Eigen::MatrixXd box = learner::interpolator_box_points(inputs, kBoxRows);
    for (Eigen::Index c = 0; c < box.cols(); ++c) {
      for (Eigen::Index i = 0; i < box.rows(); ++i) rows.push_back(static_cast<float>(box(i, c)));
    }
  }
  const std::size_t count = rows.size() / inputs;
  Fnv fnv;
  std::string values;
  if (fixed) {
    const nn::MlpQ16 mlp = model.mlp_q16();
    std::vector<std::int16_t> in(inputs), out(outputs), scratch(nn::scratch_elements(mlp, 1));
    for (std::size_t r = 0; r < count; ++r) {
      for (std::uint32_t i = 0; i < inputs; ++i) {
        in[i] = nn::to_fixed(rows[r * inputs + i], mlp.input_frac_bits());
        values += (i == 0 ? "\n    " : " ") + std::to_string(in[i]) + ",";
      }
      nn::forward(mlp, in.data(), 1, out.data(), scratch.data());
      for (const std::int16_t v : out) fnv.absorb(static_cast<std::uint32_t>(static_cast<std::int32_t>(v)));
      if (policy) fnv.absorb(static_cast<std::uint32_t>(nn::beta_mean_q15(out[0], out[1], mlp.output_frac_bits())));
    }
  } else {
    const nn::MlpF32 mlp = model.mlp_f32();
    std::vector<float> out(outputs), scratch(nn::scratch_elements(mlp, 1));
    for (std::size_t r = 0; r < count; ++r) {
      for (std::uint32_t i = 0; i < inputs; ++i) {
        std::uint32_t b;
        std::memcpy(&b, &rows[r * inputs + i], 4);
        values += (i == 0 ? "\n    " : " ") + std::to_string(b) + "u,";
      }
      nn::forward_reference(mlp, rows.data() + r * inputs, 1, out.data(), scratch.data());
      for (const float v : out) {
        std::uint32_t b;
        std::memcpy(&b, &v, 4);
        fnv.absorb(b);
      }
    }
  }
  char reference[16];
  std::snprintf(reference, sizeof reference, "%08x", static_cast<unsigned>(fnv.hash));
  std::string text = "/* Generated by make_check_inputs from " + std::string(argv[1]) +
                     "; the rows model_check.c runs and nn/'s FNV-1a of their outputs on the host. */\n"
                     "#define IMIN_CHECK_ROWS " +
                     std::to_string(count) + "\n#define IMIN_CHECK_BETA " + (policy ? "1" : "0") +
                     "\n#define IMIN_CHECK_REFERENCE \"" + reference + "\"\n" +
                     (fixed ? "static const int16_t imin_check_rows[" : "static const uint32_t imin_check_rows[") +
                     std::to_string(rows.size()) + "] = {" + values + "\n};\n";
  const hal::FileResult result = hal::write_file_atomically(argv[2], text.data(), text.size());
  if (!result.ok) {
    std::fprintf(stderr, "%s: cannot write: %s\n", argv[2], result.reason);
    return 1;
  }
  std::printf("nn/ reference %s over %zu rows\n", reference, count);
  return 0;
}
