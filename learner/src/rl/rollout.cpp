#include "learner/rl/rollout.hpp"

#include <algorithm>
#include <thread>

#include "hal/fatal.hpp"

namespace learner {

// Keeps every point of the run, and after it the features of the state the run ended in.
class RolloutWorker::Recorder final : public kernel::ObservationSink {
 public:
  explicit Recorder(RolloutWorker& worker) : worker_(worker) {}
  bool bootstrap = false;  // the step after the run: features only
  void on_point(const kernel::DensePoint& p) override {
    if (bootstrap) {
      features_of(p, worker_.bootstrap_.data() + static_cast<std::ptrdiff_t>(p.ordinal) * kernel::kFeatureCount);
      worker_.has_bootstrap_[p.ordinal] = 1;
      return;
    }
    if (p.time_ms < worker_.record_from_ms_) return;
    Point& q = worker_.points_.emplace_back();
    q.ordinal = p.ordinal;
    q.end = p.end;
    q.time_ms = p.time_ms;
    q.action = p.action;
    q.speed = p.speed_mps;
    q.next_speed = p.next_speed_mps;
    q.route = p.route_m;
    q.sighted = p.sighted;
    features_of(p, q.features);
  }
  void on_exit(std::uint32_t, std::int64_t, std::int64_t) override {}

 private:
  // The features the policy saw at `p`, or, under another driver, the ones it would have seen.
  void features_of(const kernel::DensePoint& p, float* out) const {
    if (p.features != nullptr) {
      std::copy(p.features, p.features + kernel::kFeatureCount, out);
    } else {
      kernel::observation_features(worker_.model_, p, out);
    }
  }
  RolloutWorker& worker_;
};

RolloutWorker::RolloutWorker(const kernel::Model& model)
    : model_(model), simulator_(model), initial_(model), state_(model) {
  steps_ = model.duration_ms / model.interval_ms;
  const std::size_t vehicles = std::min<std::size_t>(model.max_running, model.spawns.size());
  points_.reserve(std::min(kReservedPoints, vehicles * static_cast<std::size_t>(steps_)));
  bootstrap_.assign(model.spawns.size() * kernel::kFeatureCount, 0.0f);
  has_bootstrap_.assign(model.spawns.size(), 0);
}

void RolloutWorker::start(const kernel::PolicyInput& policy) {
  IMIN_ASSERT(model_.driver == kernel::DriverKind::policy, "a policy rollout needs the policy driver");
  const kernel::Expected<void> set = simulator_.set_policy(policy);
  IMIN_ASSERT(set.ok(), "the policy network has the policy driver's shape");
  start();
}

void RolloutWorker::start() {
  state_ = initial_;
  taken_ = 0;
  points_.clear();
  std::fill(has_bootstrap_.begin(), has_bootstrap_.end(), 0);
}

bool RolloutWorker::step() {
  if (taken_ > steps_) return false;
  Recorder recorder(*this);
  recorder.bootstrap = taken_ == steps_;
  simulator_.step(state_, &recorder);
  ++taken_;
  return taken_ <= steps_;
}

RolloutBatch RolloutWorker::finish(std::uint32_t rollout) const {
  // Trajectories by spawn ordinal, each in time order (points arrive step by step): a counting sort.
  std::vector<std::size_t> first(model_.spawns.size() + 1, 0);
  for (const Point& p : points_) ++first[p.ordinal + 1];
  for (std::size_t k = 1; k < first.size(); ++k) first[k] += first[k - 1];
  std::vector<std::size_t> order(points_.size());
  std::vector<std::size_t> next(first.begin(), first.end() - 1);
  for (std::size_t k = 0; k < points_.size(); ++k) order[next[points_[k].ordinal]++] = k;

  RolloutBatch batch;
  const std::size_t n = points_.size();
  batch.observations.resize(kernel::kFeatureCount, static_cast<Eigen::Index>(n));
  batch.actions.resize(n);
  batch.speeds_mps.resize(n);
  batch.next_speeds_mps.resize(n);
  batch.route_m.resize(n);
  batch.time_ms.resize(n);
  batch.sighted.resize(n);
  batch.rewards.assign(n, 0.0);
  for (std::size_t s = 0; s < n; ++s) {
    const Point& p = points_[order[s]];
    for (int f = 0; f < kernel::kFeatureCount; ++f) batch.observations(f, static_cast<Eigen::Index>(s)) = p.features[f];
    batch.actions[s] = p.action;
    batch.speeds_mps[s] = p.speed;
    batch.next_speeds_mps[s] = p.next_speed;
    batch.route_m[s] = p.route;
    batch.time_ms[s] = p.time_ms;
    batch.sighted[s] = p.sighted ? 1 : 0;
  }
  for (std::uint32_t ordinal = 0; ordinal < model_.spawns.size(); ++ordinal) {
    const std::size_t count = first[ordinal + 1] - first[ordinal];
    if (count == 0) continue;
    const Point& last = points_[order[first[ordinal + 1] - 1]];
    IMIN_ASSERT(last.end != kernel::TrajectoryEnd::none, "every trajectory of a whole run ends");
    batch.trajectories.push_back({rollout, ordinal, first[ordinal], count, last.end});
  }
  batch.bootstrap_observations =
      Eigen::MatrixXd::Zero(kernel::kFeatureCount, static_cast<Eigen::Index>(batch.trajectories.size()));
  for (std::size_t t = 0; t < batch.trajectories.size(); ++t) {
    const Trajectory& trajectory = batch.trajectories[t];
    if (trajectory.end != kernel::TrajectoryEnd::time_limit) continue;
    IMIN_ASSERT(has_bootstrap_[trajectory.ordinal] != 0, "a vehicle cut by the time limit is still running after it");
    for (int f = 0; f < kernel::kFeatureCount; ++f) {
      batch.bootstrap_observations(f, static_cast<Eigen::Index>(t)) =
          bootstrap_[static_cast<std::size_t>(trajectory.ordinal) * kernel::kFeatureCount + f];
    }
  }
  return batch;
}

RolloutBatch RolloutWorker::run(const kernel::PolicyInput& policy, std::uint32_t rollout) {
  start(policy);
  while (step()) {
  }
  return finish(rollout);
}

RolloutBatch RolloutWorker::run(std::uint32_t rollout) {
  start();
  while (step()) {
  }
  return finish(rollout);
}

RolloutBatch concatenate(std::vector<RolloutBatch> parts) {
  if (parts.size() == 1) return std::move(parts.front());
  RolloutBatch all;
  std::size_t n = 0, trajectories = 0;
  for (const RolloutBatch& part : parts) {
    n += part.samples();
    trajectories += part.trajectories.size();
  }
  all.observations.resize(kernel::kFeatureCount, static_cast<Eigen::Index>(n));
  all.bootstrap_observations.resize(kernel::kFeatureCount, static_cast<Eigen::Index>(trajectories));
  std::size_t at = 0, t_at = 0;
  for (const RolloutBatch& part : parts) {
    const auto m = static_cast<Eigen::Index>(part.samples());
    all.observations.middleCols(static_cast<Eigen::Index>(at), m) = part.observations;
    const auto tm = static_cast<Eigen::Index>(part.trajectories.size());
    all.bootstrap_observations.middleCols(static_cast<Eigen::Index>(t_at), tm) = part.bootstrap_observations;
    const auto append = [](auto& to, const auto& from) { to.insert(to.end(), from.begin(), from.end()); };
    append(all.actions, part.actions);
    append(all.speeds_mps, part.speeds_mps);
    append(all.next_speeds_mps, part.next_speeds_mps);
    append(all.route_m, part.route_m);
    append(all.time_ms, part.time_ms);
    append(all.sighted, part.sighted);
    append(all.rewards, part.rewards);
    for (Trajectory trajectory : part.trajectories) {
      trajectory.first += at;
      all.trajectories.push_back(trajectory);
    }
    at += part.samples();
    t_at += part.trajectories.size();
  }
  return all;
}

RolloutBatch collect_rollouts(const kernel::Model& model, const nn::Model& network,
                              const std::vector<std::uint64_t>& seeds, int threads, std::int64_t record_from_ms) {
  std::vector<RolloutBatch> parts(seeds.size());
  const std::size_t workers =
      std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), seeds.size()));
  // Worker w runs rollouts w, w + workers, ...; each result lands in its own slot, so the order of the batch is
  // the order of the seeds whatever the threads do.
  const auto work = [&](std::size_t w) {
    RolloutWorker worker(model);
    worker.record_from(record_from_ms);
    for (std::size_t k = w; k < seeds.size(); k += workers) {
      parts[k] = worker.run({network, true, seeds[k]}, static_cast<std::uint32_t>(k));
    }
  };
  if (workers == 1) {
    work(0);
  } else {
    std::vector<std::thread> pool;
    for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work, w);
    work(0);
    for (std::thread& t : pool) t.join();
  }
  return concatenate(std::move(parts));
}

}  // namespace learner
