// The paper's evaluation metrics (DESIGN.md section 6), between an expert's dense trajectories and a generated
// set of the same vehicles:
//   RMSE_pos (km) = mean over seconds t of sqrt(mean over the expert vehicles present at t of (l - l^)^2), l the
//     distance travelled along the route;
//   RMSE_speed (m/s) likewise with speeds;
//   RMSE_time (s) = sqrt(mean over expert vehicles with a travel time of (d - d^)^2).
// A vehicle the generated set does not have at a second the expert has it counts as the paper's evaluation counts
// it (its released utils/traj_utils.py): speed 0, and position where it was last seen (the end of its run when it
// has left; 0 before it entered). A generated vehicle that never completes its trip is given the time from its entry
// to the end of the generated run, a lower bound that still counts against it.
#pragma once

#include <cstdint>
#include <vector>

namespace learner {

// One point of a trajectory.
struct TrajectorySample {
  std::int64_t time_ms = 0;
  double route_m = 0.0;
  double speed_mps = 0.0;
  std::uint32_t drivable = 0;  // the lane it is on (the paper's metrics group by it)
  double position_m = 0.0;     // on that lane, from its start
};

// One vehicle's trajectory: its samples in time order, and its travel time when it completed the trip.
struct VehicleTrack {
  std::uint32_t vehicle = 0;  // an id shared by the expert and the generated set (the spawn ordinal)
  std::vector<TrajectorySample> samples;
  bool completed = false;  // travel_time_s is the time of the whole trip
  double travel_time_s = 0.0;
};

// What compare_trajectories found.
struct TrajectoryMetrics {
  double rmse_pos_km = 0.0;
  double rmse_speed_mps = 0.0;
  double rmse_time_s = 0.0;
  std::size_t seconds = 0;  // seconds with at least one expert vehicle
  std::size_t expert_vehicles = 0;
  std::size_t missing_vehicles = 0;  // expert vehicles the generated set never has
  std::size_t timed_vehicles = 0;    // expert vehicles with a travel time (those RMSE_time covers)
};

// The metrics of `generated` against `expert` (each sorted by vehicle, samples in time order, times whole seconds
// of the same clock); `generated_end_ms` is the end of the generated run.
TrajectoryMetrics compare_trajectories(const std::vector<VehicleTrack>& expert,
                                       const std::vector<VehicleTrack>& generated, std::int64_t generated_end_ms);

// The ring's travel time: the seconds from a track's first sample until its route distance has grown by
// `lap_m`; `completed` stays false when it never does.
void set_first_lap_time(VehicleTrack& track, double lap_m);

}  // namespace learner
