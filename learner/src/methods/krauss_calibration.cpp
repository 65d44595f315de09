#include "learner/methods/krauss_calibration.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "kernel/canonical_hash.hpp"
#include "kernel/random/samplers.hpp"
#include "learner/eval/evaluation.hpp"
#include "learner/streams.hpp"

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

double calibration_loss(const kernel::Model& model, const std::vector<VehicleTrack>& sightings,
                        const KraussParameters& p) {
  std::int64_t end_ms = 0;
  const std::vector<VehicleTrack> simulated = driver_tracks(with_krauss_parameters(model, p), &end_ms);
  return sighting_loss(sightings, simulated, end_ms);
}

namespace {

class RandomSearch final : public KraussSearch {
 public:
  RandomSearch(int draws, const kernel::random::RandomStream& random) : left_(draws), random_(random) {
    if (left_ > 0) draw();
  }
  bool next(KraussParameters* p) const override {
    if (left_ <= 0) return false;
    *p = next_;
    return true;
  }
  void tell(double) override {
    if (--left_ > 0) draw();
  }

 private:
  void draw() {
    const std::array<double, 3> x = {kernel::random::uniform01(random_), 0.5 * kernel::random::uniform01(random_),
                                     0.5 * kernel::random::uniform01(random_)};
    next_ = from_normalised(x);
  }
  int left_;
  kernel::random::RandomStream random_;
  KraussParameters next_;
};

class TabuSearch final : public KraussSearch {
 public:
  explicit TabuSearch(int moves) : moves_(moves) { queue_ = {current_}; }
  bool next(KraussParameters* p) const override {
    if (done_) return false;
    *p = parameters(queue_[at_]);
    return true;
  }
  void tell(double loss) override {
    const Point g = queue_[at_++];
    evaluated_.insert(g);
    if (!started_) {  // the start point
      started_ = true;
      current_loss_ = loss;
      prepare_move();
      return;
    }
    if (loss < move_best_loss_) {
      move_best_loss_ = loss;
      move_best_ = g;
    }
    if (at_ < queue_.size()) return;
    if (!(move_best_loss_ < current_loss_)) {  // no neighbour improves: a local minimum of the walk
      done_ = true;
      return;
    }
    current_ = move_best_;
    current_loss_ = move_best_loss_;
    ++moves_done_;
    prepare_move();
  }

 private:
  // Grid indices: speed 0.1 + 0.05 i (i < 14), accelerations 0.1 + 0.05 j (j < 8).
  using Point = std::array<int, 3>;
  static KraussParameters parameters(const Point& g) {
    return from_normalised({0.1 + 0.05 * g[0], 0.1 + 0.05 * g[1], 0.1 + 0.05 * g[2]});
  }
  // The next move's candidates: the 10 nearest grid points (Euclidean in grid units, ties by index order) not
  // evaluated yet; none, or no moves left, ends the search.
  void prepare_move() {
    std::vector<std::pair<int, Point>> candidates;
    for (int i = 0; i < 14 && moves_done_ < moves_; ++i) {
      for (int j = 0; j < 8; ++j) {
        for (int k = 0; k < 8; ++k) {
          const Point g = {i, j, k};
          if (evaluated_.count(g) != 0) continue;
          const int d = (i - current_[0]) * (i - current_[0]) + (j - current_[1]) * (j - current_[1]) +
                        (k - current_[2]) * (k - current_[2]);
          candidates.push_back({d, g});
        }
      }
    }
    if (candidates.empty()) {
      done_ = true;
      return;
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    if (candidates.size() > 10) candidates.resize(10);
    queue_.clear();
    for (const auto& [d, g] : candidates) queue_.push_back(g);
    at_ = 0;
    move_best_ = queue_.front();
    move_best_loss_ = HUGE_VAL;
  }

  int moves_;
  int moves_done_ = 0;
  bool started_ = false;
  bool done_ = false;
  Point current_ = {10, 6, 6};  // (0.6, 0.4, 0.4)
  double current_loss_ = 0.0;
  std::vector<Point> queue_;
  std::size_t at_ = 0;
  Point move_best_ = {0, 0, 0};
  double move_best_loss_ = HUGE_VAL;
  std::set<Point> evaluated_;
};

// `result` with the evaluation (p, loss) recorded after the others.
void record_in(CalibrationResult& result, const KraussParameters& p, double loss) {
  result.evaluated.push_back({p, loss});
  if (result.evaluated.size() == 1 || loss < result.best.loss) result.best = result.evaluated.back();
}

}  // namespace

std::unique_ptr<KraussSearch> random_search(int draws, const kernel::random::RandomStream& random) {
  return std::make_unique<RandomSearch>(draws, random);
}

std::unique_ptr<KraussSearch> tabu_search(int moves) { return std::make_unique<TabuSearch>(moves); }

CalibrationResult run_search(const kernel::Model& model, const std::vector<VehicleTrack>& sightings,
                             KraussSearch& search) {
  CalibrationResult result;
  KraussParameters p;
  while (search.next(&p)) {
    const double loss = calibration_loss(model, sightings, p);
    record_in(result, p, loss);
    search.tell(loss);
  }
  return result;
}

KraussCalibration::KraussCalibration(const kernel::Model& model, std::vector<VehicleTrack> sightings,
                                     std::string method, std::function<std::unique_ptr<KraussSearch>()> make_search,
                                     std::uint64_t planned)
    : model_(model),
      sightings_(std::move(sightings)),
      method_(std::move(method)),
      make_search_(std::move(make_search)),
      search_(make_search_()),
      planned_(planned) {}

void KraussCalibration::record(const KraussParameters& p, double loss) {
  record_in(result_, p, loss);
  search_->tell(loss);
}

bool KraussCalibration::finished() const {
  KraussParameters p;
  return iterations_done() >= planned_ || !search_->next(&p);
}

IterationReport KraussCalibration::iterate() {
  KraussParameters p;
  if (!search_->next(&p)) return {iterations_done(), {}};
  record(p, calibration_loss(model_, sightings_, p));
  const CalibrationStep& s = result_.evaluated.back();
  return {iterations_done(),
          {{"max_speed_mps", s.parameters.max_speed_mps, 3},
           {"max_accel_mps2", s.parameters.max_accel_mps2, 3},
           {"max_decel_mps2", s.parameters.max_decel_mps2, 3},
           {"loss", s.loss, 4},
           {"best_loss", result_.best.loss, 4}}};
}

Checkpoint KraussCalibration::checkpoint() const {
  Checkpoint c;
  c.method = method_;
  c.iteration = iterations_done();
  std::vector<double> table;
  for (const CalibrationStep& s : result_.evaluated) {
    table.insert(table.end(),
                 {s.parameters.max_speed_mps, s.parameters.max_accel_mps2, s.parameters.max_decel_mps2, s.loss});
  }
  c.put_table("evaluations", 4, std::move(table));
  return c;
}

kernel::Expected<void> KraussCalibration::restore(const Checkpoint& c) {
  kernel::Expected<std::vector<double>> table = c.table("evaluations", 4);
  if (!table.ok()) return table.error();
  const std::vector<double>& v = table.value();
  if (c.iteration != v.size() / 4) {
    return kernel::Error{"the checkpoint has " + std::to_string(v.size() / 4) +
                         " evaluations; its iteration count is " + std::to_string(c.iteration)};
  }
  // The evaluations are replayed through a new search: their losses are taken, not simulated again, and each must
  // be what the search asks for at its position, bit for bit. Nothing changes unless all of them fit.
  std::unique_ptr<KraussSearch> search = make_search_();
  CalibrationResult result;
  for (std::size_t k = 0; k * 4 < v.size(); ++k) {
    const KraussParameters known = {v[4 * k], v[4 * k + 1], v[4 * k + 2]};
    KraussParameters p;
    if (!search->next(&p)) {
      return kernel::Error{"the checkpoint has " + std::to_string(v.size() / 4) +
                           " evaluations; this search makes only " + std::to_string(k)};
    }
    if (p.max_speed_mps != known.max_speed_mps || p.max_accel_mps2 != known.max_accel_mps2 ||
        p.max_decel_mps2 != known.max_decel_mps2) {
      return kernel::Error{"evaluation " + std::to_string(k + 1) +
                           " of the checkpoint has other parameters than this search draws: it is from another search "
                           "(method, seed or expert)"};
    }
    record_in(result, p, v[4 * k + 3]);
    search->tell(v[4 * k + 3]);
  }
  search_ = std::move(search);
  result_ = std::move(result);
  return {};
}

TrainedResult KraussCalibration::result() const {
  TrainedResult r;
  r.krauss = true;
  r.max_speed_mps = result_.best.parameters.max_speed_mps;
  r.max_accel_mps2 = result_.best.parameters.max_accel_mps2;
  r.max_decel_mps2 = result_.best.parameters.max_decel_mps2;
  r.loss = result_.best.loss;
  r.summary = {{"best_max_speed_mps", r.max_speed_mps, 3},
               {"best_max_accel_mps2", r.max_accel_mps2, 3},
               {"best_max_decel_mps2", r.max_decel_mps2, 3},
               {"best_loss", r.loss, 4},
               {"evaluations", static_cast<double>(result_.evaluated.size()), 0}};
  return r;
}

std::uint64_t KraussCalibration::weight_hash() const {
  kernel::CanonicalHasher hasher;
  hasher.add_u64(result_.evaluated.size());
  for (const CalibrationStep& s : result_.evaluated) {
    for (const double x :
         {s.parameters.max_speed_mps, s.parameters.max_accel_mps2, s.parameters.max_decel_mps2, s.loss}) {
      hasher.add_f64(x);
    }
  }
  return hasher.digest();
}

namespace {

// The calibration model of a setup: its runs draw their dawdling from the training seed (the spawns stay the
// scenario seed's), so a search is one stochastic optimisation per seed, not tuned to the noise of the runs it is
// evaluated on.
kernel::Model calibration_model(const MethodSetup& setup) {
  kernel::Model model = *setup.model;
  model.seed = kernel::random::RandomStream(setup.seed, streams::kCalibrationRunSeed).next_u64();
  return model;
}

}  // namespace

// The rows' factories (method_kinds.cpp): CFM-RS draws `iterations` sets; CFM-TS takes `iterations` moves of up to
// 10 evaluations each after its start.
kernel::Expected<std::unique_ptr<Method>> make_cfm_rs(const MethodSetup& setup) {
  const kernel::random::RandomStream draws(setup.seed, streams::kCalibrationDraws);
  const int budget = setup.iterations;
  return std::unique_ptr<Method>(std::make_unique<KraussCalibration>(
      calibration_model(setup), setup.expert.tracks(), "cfm-rs", [=] { return random_search(budget, draws); },
      static_cast<std::uint64_t>(budget)));
}

kernel::Expected<std::unique_ptr<Method>> make_cfm_ts(const MethodSetup& setup) {
  const int moves = setup.iterations;
  return std::unique_ptr<Method>(std::make_unique<KraussCalibration>(
      calibration_model(setup), setup.expert.tracks(), "cfm-ts", [=] { return tabu_search(moves); },
      1 + 10 * static_cast<std::uint64_t>(moves)));
}

}  // namespace learner
