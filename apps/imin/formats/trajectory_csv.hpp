// Trajectory CSV: the dense and sparse files of a run, in the schema of data/PROVENANCE.md (the paper's columns):
// vehicle_id, t_s, lane_id, interval_s, speed_mps, pos_in_lane_m, lane_max_speed_mps, if_exit_lane,
// dist_to_signal_m, phase, if_leader, leader_speed_mps, dist_to_leader_m, action_next_speed_mps.
#pragma once

#include <string>

#include "kernel/model.hpp"
#include "kernel/observation.hpp"

namespace imin_app {

// The header line of every trajectory CSV, without the newline.
extern const char* const kTrajectoryHeader;

// The id a vehicle has in files: CityFlow's `flow_<flow>_<k>`, or `placed_<p>` for vehicles placed at time 0.
std::string vehicle_id(const kernel::Model& model, std::uint32_t ordinal);

// Appends one CSV row for `point` to `out`; numbers are written in their shortest exact decimal form. The plain
// reference (std::to_chars per number) that TrajectoryRowFormatter, which `imin simulate` uses, is tested against.
void append_trajectory_row(const kernel::Model& model, const kernel::DensePoint& point, std::string& out);

}  // namespace imin_app
