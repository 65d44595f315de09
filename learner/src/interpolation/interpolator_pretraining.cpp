#include "learner/interpolator_pretraining.hpp"

#include <algorithm>
#include <vector>

#include "kernel/observation_features.hpp"
#include "kernel/simulator.hpp"
#include "kernel/state.hpp"
#include "learner/beta_distribution.hpp"
#include "nn/activation.hpp"
#include "nn/mlp.hpp"

namespace learner {
namespace {

struct Point {
  std::uint32_t ordinal;
  std::int64_t time_ms;
  bool sighted;
  double action, speed, next_speed, route;
  float features[kernel::kFeatureCount];
};

class Collector final : public kernel::ObservationSink {
 public:
  Collector(const kernel::Model& model, double scale, std::vector<Point>& out) : model_(model), scale_(scale), out_(out) {}
  void on_point(const kernel::DensePoint& p) override {
    Point& q = out_.emplace_back();
    q.ordinal = p.ordinal;
    q.time_ms = p.time_ms;
    q.sighted = p.sighted;
    q.action = clamp_action(p.next_speed_mps / scale_);
    q.speed = p.speed_mps;
    q.next_speed = p.next_speed_mps;
    q.route = p.route_m;
    kernel::observation_features(model_, p, q.features);
  }
  void on_exit(std::uint32_t, std::int64_t, std::int64_t) override {}

 private:
  const kernel::Model& model_;
  double scale_;
  std::vector<Point>& out_;
};

}  // namespace

RolloutBatch simulated_batch(const kernel::Model& model, double speed_scale_mps) {
  std::vector<Point> points;
  {
    kernel::Simulator simulator(model);
    kernel::State state(model);
    Collector collector(model, speed_scale_mps, points);
    for (std::int64_t k = 0; k < model.duration_ms / model.interval_ms; ++k) simulator.step(state, &collector);
  }
  std::stable_sort(points.begin(), points.end(), [](const Point& a, const Point& b) {
    return a.ordinal != b.ordinal ? a.ordinal < b.ordinal : a.time_ms < b.time_ms;
  });
  RolloutBatch batch;
  const std::size_t n = points.size();
  batch.observations.resize(kernel::kFeatureCount, static_cast<Eigen::Index>(n));
  for (std::size_t s = 0; s < n; ++s) {
    const Point& p = points[s];
    for (int f = 0; f < kernel::kFeatureCount; ++f) batch.observations(f, static_cast<Eigen::Index>(s)) = p.features[f];
    batch.actions.push_back(p.action);
    batch.speeds_mps.push_back(p.speed);
    batch.next_speeds_mps.push_back(p.next_speed);
    batch.route_m.push_back(p.route);
    batch.time_ms.push_back(p.time_ms);
    batch.sighted.push_back(p.sighted ? 1 : 0);
    if (batch.trajectories.empty() || batch.trajectories.back().ordinal != p.ordinal) {
      batch.trajectories.push_back({0, p.ordinal, s, 0, kernel::TrajectoryEnd::time_limit});
    }
    ++batch.trajectories.back().count;
  }
  batch.rewards.assign(n, 0.0);
  return batch;
}

PretrainedInterpolator pretrain_interpolator(const kernel::Model& model, InDNetOptions options, std::uint64_t seed,
                                             double speed_scale_mps) {
  options.lambda = 1.0;
  PretrainedInterpolator out;
  out.net = InDNet(options, seed);
  const RolloutBatch batch = simulated_batch(model, speed_scale_mps);
  const InterpolationSet examples = downsample(batch, options.gap_input);
  out.examples = examples.size();
  Adam interpolator_adam(out.net.interpolator().parameter_count(), options.adam);
  Adam discriminator_adam(out.net.discriminator().parameter_count(), options.adam);
  kernel::random::RandomStream shuffle(seed, 0x696e'646e'6574'0004ull);
  // An epoch passes over the examples' answers as the "generated" points, so each step sees 32 examples.
  const InDNetReport r = train_indnet(out.net, interpolator_adam, discriminator_adam, examples.targets, examples,
                                      Eigen::MatrixXd(examples.inputs.rows(), 0), Eigen::MatrixXd(kDrivingPointSize, 0),
                                      options, shuffle);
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
    std::vector<std::int16_t> in(static_cast<std::size_t>(rows) * n), y(static_cast<std::size_t>(kDrivingPointSize) * n);
    std::vector<std::int16_t> scratch(nn::scratch_elements(network.mlp_q16(), n));
    for (std::size_t k = 0; k < in.size(); ++k) in[k] = nn::to_q12(static_cast<float>(inputs.data()[k]));
    nn::forward(network.mlp_q16(), in.data(), n, y.data(), scratch.data());
    for (std::size_t k = 0; k < y.size(); ++k) out.data()[k] = static_cast<double>(y[k]) / 4096.0;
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
