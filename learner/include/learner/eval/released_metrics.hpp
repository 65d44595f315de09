// The metrics as the paper's released code computes them (wingsweihua/imingail @ 7d2d187, utils/traj_utils.py;
// ../shared/reference/paper-protocol-notes.md Part 1), beside DESIGN.md's strict ones (learner/eval/metrics.hpp):
//   position   = lane order x length of the current lane's road + position in lane, where the lane order of a point
//                counts the lane changes of its vehicle so far (0 on its first lane); positions in km, road lengths
//                in the unit of the dataset's roadnet_len.json (km, except LA's, which is in metres). Coming round a
//                one-lane ring onto the same lane counts as a lane change: the paper's ring is four roads of 57.5 m,
//                whose lane order makes the position the distance travelled, and ours is one lane of 230 m, on which
//                the same rule gives the same distance;
//   RMSE_pos   = the mean over every second t of [0, episode) of sqrt(sum over the rows at t of err^2 / m), m the
//                expert vehicles at t, and 0 when m is 0. The rows at t are the outer join of both sides on the
//                vehicle: a generated-only row counts in the sum; the missing side is read as speed 0 and position
//                (its last lane order + 1) x the present side's road length when that side has been seen before
//                (else 0);
//   RMSE_time  dense:  per (vehicle, lane) group of the expert, |duration_expert - duration_generated| (a group the
//                      generated side lacks lasts 0), then the RMSE over the groups;
//              sparse: both sides reduced to the released sparse rows (released_sparse), then per expert vehicle the
//                      RMSE of the sorted timestamps paired in order (the shorter list padded with its last), then
//                      the mean over vehicles (a vehicle the generated side lacks is its expert's first timestamp).
// Only rows at whole seconds enter the per-second means (the released code selects rows by ts == t).
#pragma once

#include <cstdint>
#include <vector>

#include "kernel/model.hpp"
#include "learner/eval/metrics.hpp"

namespace learner {

// The units of the released position: positions in km, road lengths per metre as roadnet_len.json gives them.
struct ReleasedUnits {
  double road_length_per_m = 1e-3;  // 1e-3: km (Hangzhou, Intersection, the ring); 1.0: metres (LA's file)
};

// What released_metrics reads besides the trajectories.
struct ReleasedMetricOptions {
  std::int64_t episode_s = 500;     // max_episode_len: the seconds the position mean runs over
  std::int64_t interval_ms = 1000;  // the step: consecutive rows further apart are a discontinuity
  ReleasedUnits units;
};

// What released_metrics found.
struct ReleasedMetrics {
  double rmse_pos = 0.0;         // km, mixed with metres where road_length_per_m is 1 (as released on LA)
  double rmse_speed_mps = 0.0;   // the same mean over seconds, of speeds
  double rmse_pos_sparse = 0.0;  // RMSE_pos of the released sparse rows of both sides
  double rmse_time_dense_s = 0.0;
  double rmse_time_sparse_s = 0.0;
  std::size_t expert_vehicles = 0;
  std::size_t lane_groups = 0;  // expert (vehicle, lane) groups RMSE_time dense covers
};

// Every drivable's road length, metres (a lane is as long as its road): released_metrics' `lane_length_m`.
std::vector<double> road_lengths_m(const kernel::Model& model);

// The released sparse rows of `tracks` (each in time order): every vehicle's first and last row and each row
// whose next row is not `interval_ms` later (the row before a gap only, as extract_sparse_from_dense keeps).
std::vector<VehicleTrack> released_sparse(const std::vector<VehicleTrack>& tracks, std::int64_t interval_ms);

// The released metrics of `generated` against `expert` (tracks by vehicle, samples in time order with their lane
// and position in it), `lane_length_m[d]` the length of drivable d's road in metres.
ReleasedMetrics released_metrics(const std::vector<VehicleTrack>& expert, const std::vector<VehicleTrack>& generated,
                                 const std::vector<double>& lane_length_m, const ReleasedMetricOptions& options);

}  // namespace learner
