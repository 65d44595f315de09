// Rollouts (DESIGN.md section 5): one rollout is one run of the whole scenario with every vehicle driven by the
// policy in sampling mode; each vehicle's points form its own trajectory. A RolloutWorker owns a Simulator and a
// State and steps without allocating after its first step; collect_rollouts runs several rollouts (one sampling
// seed each) on several threads and concatenates them in rollout order, so the batch is bit-identical for any
// thread count.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "kernel/model.hpp"
#include "kernel/observation.hpp"
#include "kernel/observation_features.hpp"
#include "kernel/policy_input.hpp"
#include "kernel/simulator.hpp"
#include "kernel/state.hpp"

namespace learner {

// One vehicle's trajectory inside a RolloutBatch: samples [first, first + count).
struct Trajectory {
  std::uint32_t rollout = 0;  // index of the rollout in the batch
  std::uint32_t ordinal = 0;  // the vehicle's spawn ordinal
  std::size_t first = 0;
  std::size_t count = 0;
  kernel::TrajectoryEnd end = kernel::TrajectoryEnd::time_limit;
};

// The transitions of one or more rollouts, trajectory by trajectory (rollout, then spawn ordinal, then time).
struct RolloutBatch {
  Eigen::MatrixXd observations;         // kFeatureCount x samples: the features the policy saw (float, widened)
  std::vector<double> actions;          // x in (0, 1) drawn by the kernel
  std::vector<double> speeds_mps;       // at the point
  std::vector<double> next_speeds_mps;  // driven at the end of the step (after the collision guard)
  std::vector<double> route_m;          // distance travelled along the route at the point
  std::vector<std::int64_t> time_ms;
  std::vector<std::uint8_t> sighted;  // 1 where the model's cameras see the point (ImIn-GAIL's downsampler)
  std::vector<double> rewards;        // one per sample, filled by a reward function after the rollout
  std::vector<Trajectory> trajectories;
  // Per trajectory: the features of the state after its last point (for a time-limit cut, whose value is
  // bootstrapped); zero for exits.
  Eigen::MatrixXd bootstrap_observations;

  // Number of samples.
  std::size_t samples() const { return actions.size(); }
};

// Steps one rollout at a time of a Model's policy run, reusing its buffers.
class RolloutWorker {
 public:
  // A worker for `model` (must outlive the worker). Reserves room for every point of a run, up to kReservedPoints,
  // so that stepping allocates nothing. With another driver than the policy, the run is the model's own: the
  // features are computed from each point, and the actions are NaN (the driver decides no x).
  explicit RolloutWorker(const kernel::Model& model);

  // Points reserved at most (about 100 bytes each); longer runs grow their buffer as they go.
  static constexpr std::size_t kReservedPoints = std::size_t{1} << 21;

  // Starts a rollout from the model's initial state with `policy` (its layers must outlive the rollout).
  void start(const kernel::PolicyInput& policy);
  // Starts a run of a model whose driver is not the policy.
  void start();
  // Keeps only the points from `ms` on (the run still starts at 0): a window that ends at the model's duration.
  void record_from(std::int64_t ms) { record_from_ms_ = ms; }
  // Takes one step; false once the run (Model::duration_ms) and the bootstrap step after it are done.
  bool step();
  // The finished rollout as a batch of one rollout, numbered `rollout`.
  RolloutBatch finish(std::uint32_t rollout) const;
  // start, step to the end, finish.
  RolloutBatch run(const kernel::PolicyInput& policy, std::uint32_t rollout);
  // The same for a model whose driver is not the policy.
  RolloutBatch run(std::uint32_t rollout);

 private:
  struct Point {
    std::uint32_t ordinal;
    kernel::TrajectoryEnd end;
    std::int64_t time_ms;
    double action, speed, next_speed, route;
    bool sighted;
    float features[kernel::kFeatureCount];
  };
  class Recorder;

  const kernel::Model& model_;
  kernel::Simulator simulator_;
  const kernel::State initial_;
  kernel::State state_;
  std::int64_t steps_ = 0;  // steps of the run, then one bootstrap step
  std::int64_t record_from_ms_ = 0;
  std::int64_t taken_ = 0;
  std::vector<Point> points_;
  std::vector<float> bootstrap_;  // per spawn ordinal, kFeatureCount features after the run
  std::vector<std::uint8_t> has_bootstrap_;
};

// The rollouts of `network` (sampling) with sampling seeds `seeds` (one rollout each), on `threads` threads, in
// seed order; each keeps the points from `record_from_ms` on.
RolloutBatch collect_rollouts(const kernel::Model& model, const nn::Model& network,
                              const std::vector<std::uint64_t>& seeds, int threads, std::int64_t record_from_ms = 0);

// Concatenates `parts` in order into one batch.
RolloutBatch concatenate(std::vector<RolloutBatch> parts);

}  // namespace learner
