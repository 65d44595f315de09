// The calibration baselines CFM-RS and CFM-TS (DESIGN.md section 5): the Krauss model's max speed, max
// acceleration and max deceleration are fitted so that the simulated vehicles pass the expert's camera sightings
// at the expert's times and speeds. Parameters are searched in normalised units as the paper's code does (speed
// over 20 m/s, accelerations over 20 m/s^2; its bounds, reference/algorithm-notes.md section 6.1): random search
// draws 100 sets, tabu search walks a grid of step 0.05 (10 nearest neighbours per move, 30 moves).
//
// The objective, per expert sighting (vehicle, time t, route distance l, speed v): the simulated vehicle's
// passage time at l (linear between its samples) and its speed there; loss = RMSE of the time errors (s) +
// `speed_weight` x RMSE of the speed errors (m/s). A simulated vehicle that never reaches l counts as passing at
// the end of the run with speed 0.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "kernel/expected.hpp"
#include "kernel/model.hpp"
#include "kernel/random/random_stream.hpp"
#include "learner/eval/metrics.hpp"
#include "learner/methods/method.hpp"

namespace learner {

// Krauss parameters in SI units.
struct KraussParameters {
  double max_speed_mps = 0.0;
  double max_accel_mps2 = 0.0;
  double max_decel_mps2 = 0.0;
};

// The normalised search box: speed / 20 m/s, accelerations / 20 m/s^2.
inline constexpr double kSpeedUnit = 20.0;
inline constexpr double kAccelUnit = 20.0;

// `model` (a krauss or krauss1998 driver) with every vehicle's max speed, acceleration and deceleration set to
// `p`.
kernel::Model with_krauss_parameters(const kernel::Model& model, const KraussParameters& p);

// The sparse objective of `simulated` tracks against the expert's sightings (tracks of sparse points).
double sighting_loss(const std::vector<VehicleTrack>& sightings, const std::vector<VehicleTrack>& simulated,
                     std::int64_t end_ms, double speed_weight = 1.0);

// One evaluated parameter set.
struct CalibrationStep {
  KraussParameters parameters;
  double loss = 0.0;
};

// What a search found: every evaluation in order, and the best.
struct CalibrationResult {
  std::vector<CalibrationStep> evaluated;
  CalibrationStep best;
};

// A search over Krauss parameters, one evaluation at a time: next() names the parameters to evaluate (none when
// the search is over), tell() gives their loss and moves the search on. A search is a pure function of its
// construction and the losses it is told, so replaying recorded losses brings it back to where it stood.
class KraussSearch {
 public:
  virtual ~KraussSearch() = default;
  // The parameters to evaluate next, or false when the search is over.
  virtual bool next(KraussParameters* parameters) const = 0;
  // The loss of the parameters next() named.
  virtual void tell(double loss) = 0;
};

// Random search: `draws` sets uniform in max speed [0, 1] x 20 m/s and accelerations [0, 0.5] x 20 m/s^2 (a zero
// is raised to 0.01 so the model can move), three draws of `random` each.
std::unique_ptr<KraussSearch> random_search(int draws, const kernel::random::RandomStream& random);

// The paper's tabu search on the grid max speed {0.1, 0.15, ..., 0.75} x accelerations {0.1, ..., 0.45}
// (normalised), from (0.6, 0.4, 0.4): each of at most `moves` moves evaluates the 10 nearest grid points of the
// current one (Euclidean in grid units, ties in index order) that were never evaluated, and moves to the best of
// them if it improves on the current loss, else stops. (The paper's tabu list of the last 10 positions is not
// kept: every position was evaluated, so it excludes nothing the evaluated points do not; docs/LEARNER.md.)
std::unique_ptr<KraussSearch> tabu_search(int moves);

// Runs `search` to its end on `model` against the expert's sightings: every evaluation in order, and the best.
CalibrationResult run_search(const kernel::Model& model, const std::vector<VehicleTrack>& sightings,
                             KraussSearch& search);

// The loss of parameters `p` on `model` against the expert's sightings (one simulation).
double calibration_loss(const kernel::Model& model, const std::vector<VehicleTrack>& sightings,
                        const KraussParameters& p);

// CFM-RS and CFM-TS as a learner::Method (rows "cfm-rs" and "cfm-ts"): one evaluation an iteration, the
// evaluations so far as the checkpoint's table "evaluations" (max speed, max accel, max decel, loss), which a
// restore replays through a new search (refusing evaluations the search would not make), and the best
// parameters as the result.
class KraussCalibration : public Method {
 public:
  // Calibrates `model` (a krauss or krauss1998 driver; copied) against `sightings` with `search`, named `method`
  // in its checkpoints, taking at most `planned` evaluations; `make_search` builds a new search for restores.
  KraussCalibration(const kernel::Model& model, std::vector<VehicleTrack> sightings, std::string method,
                    std::function<std::unique_ptr<KraussSearch>()> make_search, std::uint64_t planned);

  const CalibrationResult& so_far() const { return result_; }

  IterationReport iterate() override;
  std::uint64_t iterations_done() const override { return result_.evaluated.size(); }
  std::uint64_t planned_iterations() const override { return planned_; }
  bool finished() const override;
  Checkpoint checkpoint() const override;
  kernel::Expected<void> restore(const Checkpoint& checkpoint) override;
  const TrainableMlp* policy() const override { return nullptr; }
  TrainedResult result() const override;
  bool finite() const override { return true; }
  std::uint64_t weight_hash() const override;

 private:
  void record(const KraussParameters& p, double loss);

  kernel::Model model_;
  std::vector<VehicleTrack> sightings_;
  std::string method_;
  std::function<std::unique_ptr<KraussSearch>()> make_search_;
  std::unique_ptr<KraussSearch> search_;
  std::uint64_t planned_;
  CalibrationResult result_;
};

}  // namespace learner
