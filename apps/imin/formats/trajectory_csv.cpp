#include "formats/trajectory_csv.hpp"

#include <charconv>

namespace imin_app {

const char* const kTrajectoryHeader =
    "vehicle_id,t_s,lane_id,interval_s,speed_mps,pos_in_lane_m,lane_max_speed_mps,if_exit_lane,dist_to_signal_m,"
    "phase,if_leader,leader_speed_mps,dist_to_leader_m,action_next_speed_mps";

namespace {

void append_number(double value, std::string& out) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  out.append(text, result.ptr);
}

}  // namespace

std::string vehicle_id(const kernel::Model& model, std::uint32_t ordinal) {
  const kernel::Spawn& spawn = model.spawns[ordinal];
  if (spawn.placed) return "placed_" + std::to_string(spawn.flow);
  return "flow_" + std::to_string(spawn.flow) + "_" + std::to_string(spawn.index_in_flow);
}

void append_trajectory_row(const kernel::Model& model, const kernel::DensePoint& p, std::string& out) {
  out += vehicle_id(model, p.ordinal);
  out += ',';
  append_number(static_cast<double>(p.time_ms) / 1000.0, out);
  out += ',';
  out += model.drivables[p.drivable].id;
  out += ',';
  append_number(static_cast<double>(model.interval_ms) / 1000.0, out);
  out += ',';
  append_number(p.speed_mps, out);
  out += ',';
  append_number(p.position_m, out);
  out += ',';
  append_number(p.max_speed_mps, out);
  out += p.exit_lane ? ",1," : ",0,";
  append_number(p.distance_to_signal_m, out);
  out += p.green ? ",1," : ",0,";
  out += p.has_leader ? "1," : "0,";
  append_number(p.leader_speed_mps, out);
  out += ',';
  append_number(p.gap_m, out);
  out += ',';
  append_number(p.next_speed_mps, out);
  out += '\n';
}

}  // namespace imin_app
