// The committed interpolators of results/runs (ImIn-GAIL's, on the ring and on LA 1x4) in int16 against float32 on
// expert points they never saw: a run of each dataset's expert model on another seed than the expert's (the ring's
// IDM expert with its spread and noise, seed 2; LA's CityFlow 2019 driver, seed 1), downsampled at the dataset's
// cameras (the ring's four points, LA's signal zones), every
// dense point between two sightings an example with its answer. The int16 export (quantize_over_its_box, as `imin
// export --quantize int16` makes it) must interpolate them with an RMSE within 2 % of the float model's, and differ
// from it by at most 0.01 of the outputs' range on every one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "kernel/model_builder.hpp"
#include "kernel/spec/scenario_catalog.hpp"
#include "learner/data/interpolation_set.hpp"
#include "learner/data/interpolator_pretraining.hpp"
#include "learner/export/quantization_check.hpp"
#include "nn/model_file.hpp"

namespace {

struct Case {
  const char* run;
  const char* scenario;
  kernel::ModelOptions options;
};

std::vector<Case> cases() {
  kernel::ModelOptions ring;
  ring.driver = kernel::DriverKind::idm;
  ring.idm_spread = 0.1;
  ring.idm_accel_noise_mps2 = 0.3;
  ring.seed = 2;
  ring.cameras = kernel::parse_camera_options("points:0,57.5,115,172.5").value();  // the ring's cameras (run_spec)
  kernel::ModelOptions la;
  la.cityflow_version = kernel::CityflowVersion::v2019;
  la.seed = 1;
  la.cameras = kernel::parse_camera_options("signals").value();
  return {{"table2-ring-imin-gail-seed1", "ring", ring}, {"table2-la_1x4-imin-gail-seed1", "la_1x4", la}};
}

// The model file at `path`, read into `storage`.
nn::Model read(const std::string& path, std::vector<std::uint32_t>& storage) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << path;
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  storage.assign(nn::model_storage_bytes(bytes.data(), bytes.size()) / 4 + 1, 0);
  nn::Model model;
  nn::ModelError error;
  EXPECT_TRUE(nn::read_model(bytes.data(), bytes.size(), storage.data(), storage.size() * 4, &model, &error))
      << path << ": " << error.message;
  return model;
}

// Every model kept in results/runs (results/MODELS.md: GAIL and ImIn-GAIL policies and ImIn-GAIL's interpolators)
// exports to int16 within the default limit, 0.01 of the action's (or outputs') range, as `imin export` checks it.
TEST(CommittedModels, EveryOneExportsToInt16WithinTheDefaultLimit) {
  int checked = 0;
  for (const char* run : {"table2-ring-gail-seed1", "table2-ring-imin-gail-seed1", "table2-la_1x4-gail-seed1",
                          "table2-la_1x4-imin-gail-seed1"}) {
    for (const char* file : {"model.imn", "model.interpolator.imn"}) {
      const std::string path = std::string(IMIN_SOURCE_DIR) + "/results/runs/" + run + "/" + file;
      if (!std::ifstream(path)) continue;
      std::vector<std::uint32_t> storage;
      const nn::Model original = read(path, storage);
      const learner::QuantizedMlp quantized = learner::quantize_over_its_box(original.mlp_f32()).value();
      nn::Model fixed = original;
      fixed.format = nn::NumberFormat::q16;
      for (std::uint32_t k = 0; k < original.layer_count; ++k) fixed.q16[k] = quantized.layers[k];
      const learner::QuantizationCheck check = learner::check_quantization(original, fixed, quantized);
      EXPECT_TRUE(check.policy || check.interpolator) << path;
      EXPECT_TRUE(learner::accept_quantization(check, 0.01, path).ok()) << path;
      std::printf("%s/%s: worst %.2e of the range\n", run, file,
                  check.policy ? check.report.worst_action_error : check.worst_output_error);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 6);  // four policies, two interpolators
}

double rmse(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return std::sqrt((a - b).squaredNorm() / static_cast<double>(a.size()));
}

TEST(CommittedInterpolators, TheirInt16FormsInterpolateHeldOutExpertPointsWithinTwoPercent) {
  for (const Case& c : cases()) {
    std::vector<std::uint32_t> storage;
    const nn::Model original =
        read(std::string(IMIN_SOURCE_DIR) + "/results/runs/" + c.run + "/model.interpolator.imn", storage);
    const learner::QuantizedMlp quantized = learner::quantize_over_its_box(original.mlp_f32()).value();
    nn::Model fixed = original;
    fixed.format = nn::NumberFormat::q16;
    for (std::uint32_t k = 0; k < original.layer_count; ++k) fixed.q16[k] = quantized.layers[k];

    const kernel::Model model = kernel::build_model(kernel::spec::load_scenario(c.scenario).value(), c.options).value();
    const learner::RolloutBatch batch = learner::simulated_batch(model, 20.0);
    const bool gap_input = original.f32[0].inputs == static_cast<std::uint32_t>(learner::interpolator_input_size(true));
    const learner::InterpolationSet set =
        learner::downsample(batch, learner::generated_driving_points(batch), gap_input);
    ASSERT_GT(set.size(), 100u) << c.run;
    const Eigen::MatrixXd float_out = learner::run_interpolator(original, set.inputs);
    const Eigen::MatrixXd fixed_out = learner::run_interpolator(fixed, set.inputs);
    const double float_rmse = rmse(float_out, set.targets), fixed_rmse = rmse(fixed_out, set.targets);
    // And point by point: the export's own limit, 0.01 of the outputs' [-1, 1] range, on these real points.
    const double worst = (fixed_out - float_out).cwiseAbs().maxCoeff() / 2.0;
    std::printf(
        "%s: %zu held-out examples; interpolation RMSE float32 %.6f, int16 %.6f (ratio %.4f); worst output "
        "difference %.2e of the range\n",
        c.run, set.size(), float_rmse, fixed_rmse, fixed_rmse / float_rmse, worst);
    EXPECT_NEAR(fixed_rmse / float_rmse, 1.0, 0.02) << c.run;
    EXPECT_LE(worst, 0.01) << c.run;
  }
}

}  // namespace
