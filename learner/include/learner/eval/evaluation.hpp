// Evaluation (DESIGN.md section 6, the strict protocol): the model drives every vehicle of the scenario at once, with
// the expert's spawns (a policy by its Beta mean, or a driver model), and its dense trajectories are compared with
// the expert's (learner/eval/metrics.hpp); on a ring, where nobody leaves, travel time is the first lap's.
#pragma once

#include <cstdint>
#include <vector>

#include "kernel/expected.hpp"
#include "kernel/model.hpp"
#include "kernel/state.hpp"
#include "learner/data/expert_data.hpp"
#include "learner/eval/metrics.hpp"
#include "nn/model_file.hpp"

namespace learner {

// The trajectories of one run of `model` (policy driver) with `network`'s Beta mean: every vehicle's route
// distance and speed per step, and its travel time when it left the network. `end_ms` receives the run's end.
std::vector<VehicleTrack> policy_tracks(const kernel::Model& model, const nn::Model& network, std::int64_t* end_ms);

// The same for a model whose driver needs no policy (cityflow, krauss, idm, ...).
std::vector<VehicleTrack> driver_tracks(const kernel::Model& model, std::int64_t* end_ms);

// How an evaluated policy picks its action: the Beta mean (DESIGN.md), or a draw from the head with its own seed
// (the paper's released test samples, with torch seed 500).
struct PolicyAction {
  bool sample = false;
  std::uint64_t sample_seed = 0;
};

// How an expert's dense.csv recorded its vehicles, so that generated tracks can be read the same way.
struct RecordingRule {
  bool from_first_step = false;  // each vehicle first recorded after its first step (the paper's environment)
};

// The trajectories of one run of `model` (with `network` for the policy driver, else nullptr) as a dense.csv
// records them: points on lanes only (lane links left out), each vehicle's travel time read from its points as
// expert_tracks reads an expert's (first to last point, for those whose last point comes before the run's last).
// `counters` (may be null) receives the run's final counters (kernel::check_finite_speeds takes them).
std::vector<VehicleTrack> recorded_tracks(const kernel::Model& model, const nn::Model* network,
                                          const RecordingRule& rule, std::int64_t* end_ms,
                                          kernel::StateCounters* counters = nullptr, const PolicyAction& action = {});

// The expert's tracks, a vehicle counted as having completed its trip when its last point comes before the last
// second of the data (it left the network; the others were still driving when the recording stopped).
std::vector<VehicleTrack> expert_tracks(const ExpertTrajectories& expert);

// On a ring nobody leaves: each track's travel time becomes the time of its first lap of `lap_m`.
void use_first_lap_times(std::vector<VehicleTrack>& tracks, double lap_m);

// The metrics of `network` driving `model` against `expert` (their travel times as the caller set them);
// `ring_lap_m` > 0 measures travel time as the first lap on both sides.
TrajectoryMetrics evaluate_policy(const kernel::Model& model, const nn::Model& network,
                                  std::vector<VehicleTrack> expert, double ring_lap_m = 0.0);

// The lap of a looping path (a ring), 0 for a network vehicles leave.
double lap_length_m(const kernel::Model& model);

// One evaluation against an expert: the expert's tracks and the generated ones (travel times as compared) and their
// metrics.
struct ExpertComparison {
  std::vector<VehicleTrack> expert;
  std::vector<VehicleTrack> generated;
  TrajectoryMetrics metrics;
  bool first_lap = false;  // travel times are the first lap's (a ring)
};

// The protocol: `model` (with `network` for the policy driver, else nullptr, taking `action`) driven once, its tracks
// read by `rule` as the expert's `dense` trajectories were recorded, and compared with them; refuses a run whose speeds
// stopped being finite (kernel::check_finite_speeds' message).
kernel::Expected<ExpertComparison> compare_with_expert(const kernel::Model& model, const nn::Model* network,
                                                       const ExpertTrajectories& dense, const RecordingRule& rule,
                                                       const PolicyAction& action = {});

}  // namespace learner
