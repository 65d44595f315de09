#include "learner/methods/krauss_calibration.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <map>
#include <set>

#include "kernel/random/samplers.hpp"
#include "learner/eval/evaluation.hpp"

namespace learner {
namespace {

// Passage time (ms) and speed of `track` at route distance `l`; false when it never gets there.
bool passage_at(const VehicleTrack& track, double l, double* time_ms, double* speed) {
  const std::vector<TrajectorySample>& s = track.samples;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s[k].route_m < l) continue;
    if (k == 0 || s[k].route_m == s[k - 1].route_m) {
      *time_ms = static_cast<double>(s[k].time_ms);
      *speed = s[k].speed_mps;
      return true;
    }
    const double f = (l - s[k - 1].route_m) / (s[k].route_m - s[k - 1].route_m);
    *time_ms = static_cast<double>(s[k - 1].time_ms) + f * static_cast<double>(s[k].time_ms - s[k - 1].time_ms);
    *speed = s[k - 1].speed_mps + f * (s[k].speed_mps - s[k - 1].speed_mps);
    return true;
  }
  return false;
}

double loss_of(const kernel::Model& model, const std::vector<VehicleTrack>& sightings, const KraussParameters& p) {
  std::int64_t end_ms = 0;
  const std::vector<VehicleTrack> simulated = driver_tracks(with_krauss_parameters(model, p), &end_ms);
  return sighting_loss(sightings, simulated, end_ms);
}

// Evaluates parameter sets in the search's order: a known evaluation is replayed when its parameters are the
// ones asked for (bit for bit), else the model is simulated.
class Evaluator {
 public:
  Evaluator(const kernel::Model& model, const std::vector<VehicleTrack>& sightings, const CalibrationLog& log)
      : model_(model), sightings_(sightings), log_(log) {}

  // The loss of `p`, recorded in the result; false when the known evaluation at this position differs.
  bool evaluate(const KraussParameters& p, double* loss) {
    const std::size_t k = result_.evaluated.size();
    if (k < log_.known.size()) {
      const KraussParameters& q = log_.known[k].parameters;
      if (q.max_speed_mps != p.max_speed_mps || q.max_accel_mps2 != p.max_accel_mps2 ||
          q.max_decel_mps2 != p.max_decel_mps2) {
        error_ = "evaluation " + std::to_string(k + 1) +
                 " of the checkpoint has other parameters than this search draws: it is from another search (method, "
                 "seed or expert)";
        return false;
      }
      *loss = log_.known[k].loss;
    } else {
      *loss = loss_of(model_, sightings_, p);
    }
    result_.evaluated.push_back({p, *loss});
    if (k == 0 || *loss < result_.best.loss) result_.best = result_.evaluated.back();
    if (log_.after_each) log_.after_each(result_);
    return true;
  }

  kernel::Expected<CalibrationResult> finish() {
    if (result_.evaluated.size() < log_.known.size()) {
      return kernel::Error{"the checkpoint has " + std::to_string(log_.known.size()) +
                           " evaluations; this search makes only " + std::to_string(result_.evaluated.size())};
    }
    return std::move(result_);
  }
  const std::string& error() const { return error_; }

 private:
  const kernel::Model& model_;
  const std::vector<VehicleTrack>& sightings_;
  const CalibrationLog& log_;
  CalibrationResult result_;
  std::string error_;
};

KraussParameters from_normalised(const std::array<double, 3>& x) {
  return {std::max(x[0], 0.01) * kSpeedUnit, std::max(x[1], 0.01) * kAccelUnit, std::max(x[2], 0.01) * kAccelUnit};
}

}  // namespace

kernel::Model with_krauss_parameters(const kernel::Model& model, const KraussParameters& p) {
  kernel::Model out = model;
  for (kernel::DriverParams& d : out.driver_params) {
    d.max_speed_mps = p.max_speed_mps;
    d.accel_mps2 = p.max_accel_mps2;
    d.decel_mps2 = p.max_decel_mps2;
  }
  return out;
}

double sighting_loss(const std::vector<VehicleTrack>& sightings, const std::vector<VehicleTrack>& simulated,
                     std::int64_t end_ms, double speed_weight) {
  std::map<std::uint32_t, const VehicleTrack*> by_vehicle;
  for (const VehicleTrack& t : simulated) by_vehicle[t.vehicle] = &t;
  double time_sq = 0.0, speed_sq = 0.0;
  std::size_t n = 0;
  for (const VehicleTrack& e : sightings) {
    const auto found = by_vehicle.find(e.vehicle);
    for (const TrajectorySample& s : e.samples) {
      double t = static_cast<double>(end_ms), v = 0.0;
      if (found != by_vehicle.end()) passage_at(*found->second, s.route_m, &t, &v);
      const double dt = (t - static_cast<double>(s.time_ms)) / 1000.0;
      time_sq += dt * dt;
      speed_sq += (v - s.speed_mps) * (v - s.speed_mps);
      ++n;
    }
  }
  if (n == 0) return 0.0;
  return std::sqrt(time_sq / static_cast<double>(n)) + speed_weight * std::sqrt(speed_sq / static_cast<double>(n));
}

kernel::Expected<CalibrationResult> calibrate_random_search(const kernel::Model& model,
                                                            const std::vector<VehicleTrack>& sightings, int draws,
                                                            kernel::random::RandomStream& random,
                                                            const CalibrationLog& log) {
  Evaluator evaluator(model, sightings, log);
  for (int k = 0; k < draws; ++k) {
    const std::array<double, 3> x = {kernel::random::uniform01(random), 0.5 * kernel::random::uniform01(random),
                                     0.5 * kernel::random::uniform01(random)};
    double loss = 0.0;
    if (!evaluator.evaluate(from_normalised(x), &loss)) return kernel::Error{evaluator.error()};
  }
  return evaluator.finish();
}

kernel::Expected<CalibrationResult> calibrate_tabu_search(const kernel::Model& model,
                                                          const std::vector<VehicleTrack>& sightings, int iterations,
                                                          const CalibrationLog& log) {
  // Grid indices: speed 0.1 + 0.05 i (i < 14), accelerations 0.1 + 0.05 j (j < 8).
  using Point = std::array<int, 3>;
  const auto normalised = [](const Point& g) {
    return std::array<double, 3>{0.1 + 0.05 * g[0], 0.1 + 0.05 * g[1], 0.1 + 0.05 * g[2]};
  };
  Evaluator evaluator(model, sightings, log);
  std::set<Point> evaluated;
  bool refused = false;
  const auto evaluate = [&](const Point& g) {
    evaluated.insert(g);
    double loss = HUGE_VAL;
    if (!evaluator.evaluate(from_normalised(normalised(g)), &loss)) refused = true;
    return loss;
  };
  Point current = {10, 6, 6};  // (0.6, 0.4, 0.4)
  double current_loss = evaluate(current);
  if (refused) return kernel::Error{evaluator.error()};
  std::deque<Point> tabu = {current};
  for (int it = 0; it < iterations; ++it) {
    // The 10 nearest grid points (Euclidean in grid units, ties by index order) not evaluated and not tabu.
    std::vector<std::pair<int, Point>> candidates;
    for (int i = 0; i < 14; ++i) {
      for (int j = 0; j < 8; ++j) {
        for (int k = 0; k < 8; ++k) {
          const Point g = {i, j, k};
          if (evaluated.count(g) != 0 || std::find(tabu.begin(), tabu.end(), g) != tabu.end()) continue;
          const int d = (i - current[0]) * (i - current[0]) + (j - current[1]) * (j - current[1]) +
                        (k - current[2]) * (k - current[2]);
          candidates.push_back({d, g});
        }
      }
    }
    if (candidates.empty()) break;
    std::stable_sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    if (candidates.size() > 10) candidates.resize(10);
    Point best = candidates.front().second;
    double best_loss = HUGE_VAL;
    for (const auto& [d, g] : candidates) {
      const double loss = evaluate(g);
      if (refused) return kernel::Error{evaluator.error()};
      if (loss < best_loss) {
        best_loss = loss;
        best = g;
      }
    }
    if (!(best_loss < current_loss)) break;  // no neighbour improves: a local minimum of the walk
    current = best;
    current_loss = best_loss;
    tabu.push_back(current);
    if (tabu.size() > 10) tabu.pop_front();
  }
  return evaluator.finish();
}

}  // namespace learner
