#include "learner/eval/evaluation.hpp"

#include <algorithm>
#include <map>

#include "hal/fatal.hpp"
#include "kernel/simulator.hpp"
#include "kernel/state.hpp"

namespace learner {
namespace {

// Keeps every point's route distance and speed per vehicle, and exits.
class TrackSink final : public kernel::ObservationSink {
 public:
  TrackSink(const kernel::Model& model, const RecordingRule* recorded)
      : model_(model),
        recorded_(recorded),
        tracks_(model.spawns.size()),
        exit_ms_(model.spawns.size(), -1),
        entry_ms_(model.spawns.size(), -1),
        seen_(model.spawns.size(), 0) {}
  void on_point(const kernel::DensePoint& p) override {
    if (recorded_ != nullptr) {
      if (model_.is_link(p.drivable)) return;
      const bool first = seen_[p.ordinal] == 0;
      seen_[p.ordinal] = 1;
      if (first && recorded_->from_first_step) return;
    }
    tracks_[p.ordinal].samples.push_back({p.time_ms, p.route_m, p.speed_mps, p.drivable, p.position_m});
  }
  void on_exit(std::uint32_t ordinal, std::int64_t entry_ms, std::int64_t exit_ms) override {
    entry_ms_[ordinal] = entry_ms;
    exit_ms_[ordinal] = exit_ms;
  }
  std::vector<VehicleTrack> take() {
    std::vector<VehicleTrack> out;
    std::int64_t last_ms = 0;
    for (const VehicleTrack& t : tracks_) {
      if (!t.samples.empty()) last_ms = std::max(last_ms, t.samples.back().time_ms);
    }
    for (std::uint32_t k = 0; k < tracks_.size(); ++k) {
      if (tracks_[k].samples.empty()) continue;
      VehicleTrack t = std::move(tracks_[k]);
      t.vehicle = k;
      if (recorded_ != nullptr) {  // as expert_tracks reads a dense.csv: from the points
        if (t.samples.back().time_ms < last_ms) {
          t.completed = true;
          t.travel_time_s = static_cast<double>(t.samples.back().time_ms - t.samples.front().time_ms) / 1000.0;
        }
      } else if (exit_ms_[k] >= 0) {
        t.completed = true;
        t.travel_time_s = static_cast<double>(exit_ms_[k] - entry_ms_[k]) / 1000.0;
      }
      out.push_back(std::move(t));
    }
    return out;
  }

 private:
  const kernel::Model& model_;
  const RecordingRule* recorded_;
  std::vector<VehicleTrack> tracks_;
  std::vector<std::int64_t> exit_ms_, entry_ms_;
  std::vector<std::uint8_t> seen_;
};

}  // namespace

namespace {

std::vector<VehicleTrack> run_tracks(const kernel::Model& model, const nn::Model* network, std::int64_t* end_ms,
                                     const RecordingRule* recorded = nullptr, kernel::StateCounters* counters = nullptr,
                                     const PolicyAction& action = {}) {
  kernel::Simulator simulator(model);
  if (network != nullptr) {
    const kernel::Expected<void> set = simulator.set_policy({*network, action.sample, action.sample_seed});
    IMIN_ASSERT(set.ok(), "the policy network has the policy driver's shape");
  }
  kernel::State state(model);
  TrackSink sink(model, recorded);
  const std::int64_t steps = model.duration_ms / model.interval_ms;
  for (std::int64_t k = 0; k < steps; ++k) simulator.step(state, &sink);
  if (end_ms != nullptr) *end_ms = steps * model.interval_ms;
  if (counters != nullptr) *counters = state.counters();
  return sink.take();
}

}  // namespace

std::vector<VehicleTrack> policy_tracks(const kernel::Model& model, const nn::Model& network, std::int64_t* end_ms) {
  return run_tracks(model, &network, end_ms);
}

std::vector<VehicleTrack> driver_tracks(const kernel::Model& model, std::int64_t* end_ms) {
  IMIN_ASSERT(model.driver != kernel::DriverKind::policy, "the policy driver needs a network");
  return run_tracks(model, nullptr, end_ms);
}

std::vector<VehicleTrack> recorded_tracks(const kernel::Model& model, const nn::Model* network,
                                          const RecordingRule& rule, std::int64_t* end_ms,
                                          kernel::StateCounters* counters, const PolicyAction& action) {
  IMIN_ASSERT((network != nullptr) == (model.driver == kernel::DriverKind::policy),
              "a network exactly when the driver is the policy");
  return run_tracks(model, network, end_ms, &rule, counters, action);
}

std::vector<VehicleTrack> expert_tracks(const ExpertTrajectories& expert) {
  std::int64_t last_ms = 0;
  for (const ExpertPoint& p : expert.points) last_ms = std::max(last_ms, p.time_ms);
  std::vector<std::uint8_t> completed;
  for (const ExpertPoint& p : expert.points) {
    if (completed.size() <= p.ordinal) completed.resize(p.ordinal + 1, 0);
  }
  std::vector<std::int64_t> vehicle_last(completed.size(), -1);
  for (const ExpertPoint& p : expert.points) vehicle_last[p.ordinal] = std::max(vehicle_last[p.ordinal], p.time_ms);
  for (std::size_t k = 0; k < completed.size(); ++k)
    completed[k] = vehicle_last[k] >= 0 && vehicle_last[k] < last_ms ? 1 : 0;
  return expert.tracks(completed);
}

void use_first_lap_times(std::vector<VehicleTrack>& tracks, double lap_m) {
  for (VehicleTrack& t : tracks) set_first_lap_time(t, lap_m);
}

TrajectoryMetrics evaluate_policy(const kernel::Model& model, const nn::Model& network,
                                  std::vector<VehicleTrack> expert, double ring_lap_m) {
  std::int64_t end_ms = 0;
  std::vector<VehicleTrack> generated = policy_tracks(model, network, &end_ms);
  if (ring_lap_m > 0.0) {
    use_first_lap_times(generated, ring_lap_m);
    use_first_lap_times(expert, ring_lap_m);
  }
  return compare_trajectories(expert, generated, end_ms);
}

double lap_length_m(const kernel::Model& model) {
  if (model.paths.empty() || !model.paths.front().loops) return 0.0;
  const kernel::Path& path = model.paths.front();
  const std::uint32_t last = path.first + path.count - 1;
  return model.path_start_m[last] + model.drivables[model.path_drivables[last]].length_m;
}

kernel::Expected<ExpertComparison> compare_with_expert(const kernel::Model& model, const nn::Model* network,
                                                       const ExpertTrajectories& dense, const RecordingRule& rule,
                                                       const PolicyAction& action) {
  ExpertComparison out;
  std::int64_t end_ms = 0;
  kernel::StateCounters counters;
  out.generated = recorded_tracks(model, network, rule, &end_ms, &counters, action);
  if (kernel::Expected<void> finite = kernel::check_finite_speeds(model, counters); !finite.ok()) return finite.error();
  out.expert = expert_tracks(dense);
  const double lap = lap_length_m(model);
  out.first_lap = lap > 0.0;
  if (out.first_lap) {
    use_first_lap_times(out.generated, lap);
    use_first_lap_times(out.expert, lap);
  }
  out.metrics = compare_trajectories(out.expert, out.generated, end_ms);
  return out;
}

}  // namespace learner
