#include "learner/data/interpolator_pretraining.hpp"

#include <cmath>
#include <vector>

#include "learner/distributions/beta_distribution.hpp"
#include "learner/streams.hpp"
#include "nn/activation.hpp"
#include "nn/mlp.hpp"

namespace learner {

RolloutBatch simulated_batch(const kernel::Model& model, double speed_scale_mps) {
  RolloutWorker worker(model);
  RolloutBatch batch = worker.run(0);
  // The driver decides speeds, not x: the action is the next speed it drove, scaled as the policy's would be.
  for (std::size_t s = 0; s < batch.samples(); ++s) {
    batch.actions[s] = clamp_action(batch.next_speeds_mps[s] / speed_scale_mps);
  }
  return batch;
}

PretrainedInterpolator pretrain_interpolator(const kernel::Model& model, InDNetOptions options, std::uint64_t seed,
                                             double speed_scale_mps) {
  options.lambda = 1.0;
  PretrainedInterpolator out;
  out.net = InDNet(options, seed);
  const RolloutBatch batch = simulated_batch(model, speed_scale_mps);
  const InterpolationSet examples = downsample(batch, generated_driving_points(batch), options.gap_input);
  out.examples = examples.size();
  Adam interpolator_adam(out.net.interpolator().parameter_count(), options.adam);
  Adam discriminator_adam(out.net.discriminator().parameter_count(), options.adam);
  kernel::random::RandomStream shuffle(seed, streams::kPretrainingShuffle);
  // An epoch passes over the examples' answers as the "generated" points, so each step sees 32 examples.
  const InDNetReport r =
      train_indnet(out.net, interpolator_adam, discriminator_adam, examples.targets, examples,
                   Eigen::MatrixXd(examples.inputs.rows(), 0), Eigen::MatrixXd(kDrivingPointSize, 0), options, shuffle);
  out.before = r.before;
  out.after = r.after;
  out.steps = r.steps;
  return out;
}

Eigen::MatrixXd run_interpolator(const nn::Model& network, const Eigen::MatrixXd& inputs) {
  const auto n = static_cast<std::uint32_t>(inputs.cols());
  const auto rows = static_cast<std::uint32_t>(inputs.rows());
  Eigen::MatrixXd out(kDrivingPointSize, n);
  if (n == 0) return out;
  const bool fixed = network.format == nn::NumberFormat::q16;
  // nn takes one row per sample: the column-major inputs are exactly that.
  if (fixed) {
    std::vector<std::int16_t> in(static_cast<std::size_t>(rows) * n),
        y(static_cast<std::size_t>(kDrivingPointSize) * n);
    std::vector<std::int16_t> scratch(nn::scratch_elements(network.mlp_q16(), n));
    const nn::MlpQ16 mlp = network.mlp_q16();
    for (std::size_t k = 0; k < in.size(); ++k) {
      in[k] = nn::to_fixed(static_cast<float>(inputs.data()[k]), mlp.input_frac_bits());
    }
    nn::forward(mlp, in.data(), n, y.data(), scratch.data());
    const double unit = std::ldexp(1.0, -mlp.output_frac_bits());
    for (std::size_t k = 0; k < y.size(); ++k) out.data()[k] = static_cast<double>(y[k]) * unit;
  } else {
    std::vector<float> in(static_cast<std::size_t>(rows) * n), y(static_cast<std::size_t>(kDrivingPointSize) * n);
    std::vector<float> scratch(nn::scratch_elements(network.mlp_f32(), n));
    for (std::size_t k = 0; k < in.size(); ++k) in[k] = static_cast<float>(inputs.data()[k]);
    nn::forward(network.mlp_f32(), in.data(), n, y.data(), scratch.data());
    for (std::size_t k = 0; k < y.size(); ++k) out.data()[k] = static_cast<double>(y[k]);
  }
  return out;
}

}  // namespace learner
