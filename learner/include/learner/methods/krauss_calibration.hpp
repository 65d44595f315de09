// The calibration baselines CFM-RS and CFM-TS (DESIGN.md section 5): the Krauss model's max speed, max
// acceleration and max deceleration are fitted so that the simulated vehicles pass the expert's camera sightings
// at the expert's times and speeds. Parameters are searched in normalised units as the paper's code does (speed
// over 20 m/s, accelerations over 20 m/s^2; its bounds, reference/algorithm-notes.md section 6.1): random search
// draws 100 sets, tabu search walks a grid of step 0.05 (10 nearest neighbours per move, a tabu list of 10, 30
// iterations).
//
// The objective, per expert sighting (vehicle, time t, route distance l, speed v): the simulated vehicle's
// passage time at l (linear between its samples) and its speed there; loss = RMSE of the time errors (s) +
// `speed_weight` x RMSE of the speed errors (m/s). A simulated vehicle that never reaches l counts as passing at
// the end of the run with speed 0.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "kernel/expected.hpp"
#include "kernel/model.hpp"
#include "kernel/random/random_stream.hpp"
#include "learner/eval/metrics.hpp"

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

// How a search is resumed and watched: the evaluations an interrupted run of the same search already made (their
// losses are taken instead of simulating again; each must have the parameters the search asks for at that
// position), and a callback after each evaluation with everything so far (to checkpoint and report).
struct CalibrationLog {
  std::vector<CalibrationStep> known;
  std::function<void(const CalibrationResult&)> after_each;
};

// Random search: `draws` sets uniform in max speed [0, 1] x 20 m/s and accelerations [0, 0.5] x 20 m/s^2 (a
// zero is raised to 0.01 so the model can move), from `random`. Refuses a `log.known` from another search.
kernel::Expected<CalibrationResult> calibrate_random_search(const kernel::Model& model,
                                                            const std::vector<VehicleTrack>& sightings, int draws,
                                                            kernel::random::RandomStream& random,
                                                            const CalibrationLog& log = {});

// Tabu search on the grid max speed {0.1, 0.15, ..., 0.75} x accelerations {0.1, ..., 0.45} (normalised), from
// (0.6, 0.4, 0.4): each iteration evaluates the 10 nearest grid points of the current one that are not tabu and
// not evaluated before, and moves to the best of them if it improves on the current loss (else stops); the tabu
// list keeps the last 10 positions. Refuses a `log.known` from another search.
kernel::Expected<CalibrationResult> calibrate_tabu_search(const kernel::Model& model,
                                                          const std::vector<VehicleTrack>& sightings, int iterations,
                                                          const CalibrationLog& log = {});

}  // namespace learner
