#include "learner/eval/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace learner {
namespace {

// Position and speed of a generated vehicle at `time_ms`, as the paper's evaluation reads a missing row.
TrajectorySample generated_at(const VehicleTrack* track, std::int64_t time_ms, std::size_t* cursor) {
  if (track == nullptr || track->samples.empty()) return {time_ms, 0.0, 0.0};
  const std::vector<TrajectorySample>& s = track->samples;
  while (*cursor < s.size() && s[*cursor].time_ms < time_ms) ++*cursor;
  if (*cursor < s.size() && s[*cursor].time_ms == time_ms) return s[*cursor];
  if (*cursor == 0) return {time_ms, 0.0, 0.0};   // not entered yet
  return {time_ms, s[*cursor - 1].route_m, 0.0};  // gone (or a gap): where it was last seen
}

}  // namespace

TrajectoryMetrics compare_trajectories(const std::vector<VehicleTrack>& expert,
                                       const std::vector<VehicleTrack>& generated, std::int64_t generated_end_ms) {
  TrajectoryMetrics m;
  std::map<std::uint32_t, const VehicleTrack*> by_vehicle;
  for (const VehicleTrack& g : generated) by_vehicle[g.vehicle] = &g;
  // Per second: sums of squared errors and counts over the expert vehicles present.
  std::map<std::int64_t, double> pos_sq, speed_sq;
  std::map<std::int64_t, std::size_t> present;
  double time_sq = 0.0;
  for (const VehicleTrack& e : expert) {
    ++m.expert_vehicles;
    const auto found = by_vehicle.find(e.vehicle);
    const VehicleTrack* g = found == by_vehicle.end() ? nullptr : found->second;
    if (g == nullptr || g->samples.empty()) ++m.missing_vehicles;
    std::size_t cursor = 0;
    for (const TrajectorySample& p : e.samples) {
      const TrajectorySample q = generated_at(g, p.time_ms, &cursor);
      const double dl = (p.route_m - q.route_m) / 1000.0;
      const double dv = p.speed_mps - q.speed_mps;
      pos_sq[p.time_ms] += dl * dl;
      speed_sq[p.time_ms] += dv * dv;
      ++present[p.time_ms];
    }
    if (e.completed) {
      ++m.timed_vehicles;
      double d = 0.0;
      if (g != nullptr && g->completed) {
        d = g->travel_time_s;
      } else if (g != nullptr && !g->samples.empty()) {
        d = static_cast<double>(generated_end_ms - g->samples.front().time_ms) / 1000.0;
      } else {
        d = static_cast<double>(generated_end_ms - e.samples.front().time_ms) / 1000.0;
      }
      time_sq += (e.travel_time_s - d) * (e.travel_time_s - d);
    }
  }
  for (const auto& [t, count] : present) {
    m.rmse_pos_km += std::sqrt(pos_sq[t] / static_cast<double>(count));
    m.rmse_speed_mps += std::sqrt(speed_sq[t] / static_cast<double>(count));
    ++m.seconds;
  }
  if (m.seconds > 0) {
    m.rmse_pos_km /= static_cast<double>(m.seconds);
    m.rmse_speed_mps /= static_cast<double>(m.seconds);
  }
  if (m.timed_vehicles > 0) m.rmse_time_s = std::sqrt(time_sq / static_cast<double>(m.timed_vehicles));
  return m;
}

void set_first_lap_time(VehicleTrack& track, double lap_m) {
  track.completed = false;
  if (track.samples.empty()) return;
  const TrajectorySample& first = track.samples.front();
  for (const TrajectorySample& s : track.samples) {
    if (s.route_m - first.route_m >= lap_m) {
      track.completed = true;
      track.travel_time_s = static_cast<double>(s.time_ms - first.time_ms) / 1000.0;
      return;
    }
  }
}

}  // namespace learner
