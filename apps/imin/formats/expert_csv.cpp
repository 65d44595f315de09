#include "formats/expert_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <unordered_map>
#include <vector>

#include "formats/trajectory_csv.hpp"
#include "kernel/observation_features.hpp"
#include "kernel/spec/cityflow_scenario.hpp"

namespace imin_app {
namespace {

constexpr const char* kColumns[] = {"vehicle_id",
                                    "t_s",
                                    "lane_id",
                                    "interval_s",
                                    "speed_mps",
                                    "pos_in_lane_m",
                                    "lane_max_speed_mps",
                                    "if_exit_lane",
                                    "dist_to_signal_m",
                                    "phase",
                                    "if_leader",
                                    "leader_speed_mps",
                                    "dist_to_leader_m",
                                    "action_next_speed_mps"};
constexpr std::size_t kColumnCount = sizeof kColumns / sizeof kColumns[0];

// Where a vehicle is along its path while its rows are read.
struct Progress {
  std::int64_t last_ms = 0;
  bool seen = false;
  std::uint32_t cursor = 0;  // index into the path of the drivable last seen
  double laps_m = 0.0;       // whole laps already driven (looping paths)
  double position_m = 0.0;   // on the drivable last seen
};

// Splits `line` at commas into `cells` (views into `line`).
void split(std::string_view line, std::vector<std::string_view>& cells) {
  cells.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return;
    start = comma + 1;
  }
}

// Moves `p` along the route of spawn `ordinal` to drivable `d` (from where it was last; a lane of the same road
// counts: every lane of a road has the road's length, so the route distance is the same), adding a lap when a
// looping route comes round; false when `d` is not on the route there.
bool advance_on_route(const kernel::Model& model, std::uint32_t ordinal, std::uint32_t d, double position_m,
                      Progress& p) {
  const kernel::Path& route = model.paths[model.spawns[ordinal].path];
  const auto same_place = [&](std::uint32_t on_path) {
    if (on_path == d) return true;
    const kernel::Drivable& a = model.drivables[on_path];
    const kernel::Drivable& b = model.drivables[d];
    return !model.is_link(on_path) && !model.is_link(d) && a.road == b.road;
  };
  std::uint32_t k = p.seen ? p.cursor : 0;
  std::uint32_t looked = 0;
  bool wrapped = false;
  while (looked < route.count && !same_place(model.path_drivables[route.first + k])) {
    ++looked;
    if (k + 1 < route.count) {
      ++k;
    } else if (route.loops) {
      k = 0;
      wrapped = true;
    } else {
      looked = route.count;
    }
  }
  if (looked >= route.count) return false;
  // Around a looping path and back onto the same drivable (a ring of one lane): the position falls.
  if (route.loops && p.seen && !wrapped && k == p.cursor && position_m < p.position_m) wrapped = true;
  if (wrapped) {
    const std::uint32_t last = route.first + route.count - 1;
    p.laps_m += model.path_start_m[last] + model.drivables[model.path_drivables[last]].length_m;
  }
  p.cursor = k;
  return true;
}

// The driving point of a row (its numbers by column) of spawn `ordinal` on drivable `d`, where `p` has placed it.
learner::ExpertPoint expert_point(const kernel::Model& model, std::uint32_t ordinal, std::int64_t time_ms,
                                  std::uint32_t d, const Progress& p, const double* number) {
  const kernel::Path& route = model.paths[model.spawns[ordinal].path];
  learner::ExpertPoint point;
  point.ordinal = ordinal;
  point.time_ms = time_ms;
  point.drivable = d;
  point.route_m = p.laps_m + model.path_start_m[route.first + p.cursor] + number[5];
  point.speed_mps = number[4];
  point.next_speed_mps = number[13];
  point.position_m = number[5];
  kernel::DensePoint dense;
  dense.drivable = d;
  dense.speed_mps = number[4];
  dense.position_m = number[5];
  dense.max_speed_mps = number[6];
  dense.exit_lane = number[7] != 0.0;
  dense.distance_to_signal_m = number[8];
  dense.green = number[9] != 0.0;
  dense.has_leader = number[10] != 0.0;
  dense.leader_speed_mps = number[11];
  dense.gap_m = number[12];
  kernel::observation_features(model, dense, point.features);
  return point;
}

}  // namespace

kernel::Expected<learner::ExpertTrajectories> parse_expert_csv(const std::string& text, const std::string& path,
                                                               const kernel::Model& model) {
  using kernel::Error;
  std::unordered_map<std::string, std::uint32_t> ordinal_of;
  for (std::uint32_t k = 0; k < model.spawns.size(); ++k) ordinal_of.emplace(vehicle_id(model, k), k);
  std::unordered_map<std::string, std::uint32_t> drivable_of;
  for (std::uint32_t d = 0; d < model.drivables.size(); ++d) drivable_of.emplace(model.drivables[d].id, d);

  if (text.empty()) return Error{path + ": empty; expected the header line '" + std::string(kTrajectoryHeader) + "'"};
  learner::ExpertTrajectories out;
  std::map<std::uint32_t, Progress> progress;
  std::vector<std::string_view> cells;
  std::size_t row = 0, at = 0;
  const std::string_view all(text);
  while (at < all.size()) {
    std::size_t end = all.find('\n', at);
    if (end == std::string_view::npos) end = all.size();
    std::string_view line = all.substr(at, end - at);
    at = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    ++row;
    const std::string where = path + ": row " + std::to_string(row);
    if (row == 1) {
      if (line != kTrajectoryHeader) {
        return Error{where + ": header '" + std::string(line.substr(0, 80)) + "'; expected '" + kTrajectoryHeader +
                     "'"};
      }
      continue;
    }
    if (line.empty() && at >= all.size()) break;  // the final newline
    split(line, cells);
    if (cells.size() != kColumnCount) {
      return Error{where + ": " + std::to_string(cells.size()) + " cells; expected " + std::to_string(kColumnCount)};
    }
    double number[kColumnCount] = {};
    for (std::size_t c = 1; c < kColumnCount; ++c) {
      if (c == 2) continue;  // lane_id
      const std::string_view cell = cells[c];
      const auto parsed = std::from_chars(cell.data(), cell.data() + cell.size(), number[c]);
      if (cell.empty() || parsed.ec != std::errc() || parsed.ptr != cell.data() + cell.size() ||
          !std::isfinite(number[c])) {
        return Error{where + ", column " + kColumns[c] + ": '" + std::string(cell) + "'; expected a finite number"};
      }
    }
    const auto vehicle = ordinal_of.find(std::string(cells[0]));
    if (vehicle == ordinal_of.end()) {
      return Error{where + ", column vehicle_id: '" + std::string(cells[0]) + "' is not a vehicle the scenario spawns"};
    }
    const auto lane = drivable_of.find(std::string(cells[2]));
    if (lane == drivable_of.end()) {
      return Error{where + ", column lane_id: '" + std::string(cells[2]) + "' is not a lane of the scenario"};
    }
    const std::int64_t time_ms = std::llround(number[1] * 1000.0);
    if (std::llround(number[3] * 1000.0) != model.interval_ms) {
      return Error{where + ", column interval_s: " + std::string(cells[3]) + "; expected the scenario's interval " +
                   std::to_string(static_cast<double>(model.interval_ms) / 1000.0).substr(0, 5) + " s"};
    }
    Progress& p = progress[vehicle->second];
    if (p.seen && time_ms <= p.last_ms) {
      return Error{where + ", column t_s: " + std::string(cells[1]) + " for " + std::string(cells[0]) +
                   "; expected a time after its previous row's " +
                   std::to_string(static_cast<double>(p.last_ms) / 1000.0)};
    }
    if (!advance_on_route(model, vehicle->second, lane->second, number[5], p)) {
      return Error{where + ", column lane_id: '" + std::string(cells[2]) + "' is not on the route of " +
                   std::string(cells[0]) + (p.seen ? " after its previous row" : "")};
    }
    p.seen = true;
    p.last_ms = time_ms;
    p.position_m = number[5];
    out.points.push_back(expert_point(model, vehicle->second, time_ms, lane->second, p, number));
  }
  if (out.points.empty()) return Error{path + ": no rows after the header; expected at least one driving point"};
  std::stable_sort(out.points.begin(), out.points.end(),
                   [](const learner::ExpertPoint& a, const learner::ExpertPoint& b) {
                     return a.ordinal != b.ordinal ? a.ordinal < b.ordinal : a.time_ms < b.time_ms;
                   });
  return out;
}

double expert_last_time_s(const std::string& path) {
  kernel::Expected<std::string> text = kernel::spec::read_text_file(path);
  if (!text.ok()) return 0.0;
  double last = 0.0;
  std::size_t at = text.value().find('\n');
  const std::string& t = text.value();
  while (at != std::string::npos && at + 1 < t.size()) {
    const std::size_t start = at + 1;
    const std::size_t comma = t.find(',', start);
    at = t.find('\n', start);
    if (comma == std::string::npos || (at != std::string::npos && comma > at)) continue;
    const std::size_t second = t.find(',', comma + 1);
    if (second == std::string::npos) continue;
    double value = 0.0;
    const auto parsed = std::from_chars(t.data() + comma + 1, t.data() + second, value);
    if (parsed.ec == std::errc() && std::isfinite(value)) last = std::max(last, value);
  }
  return last;
}

kernel::Expected<learner::ExpertTrajectories> read_expert_csv(const std::string& path, const kernel::Model& model) {
  kernel::Expected<std::string> text = kernel::spec::read_text_file(path);
  if (!text.ok()) return text.error();
  return parse_expert_csv(text.value(), path, model);
}

}  // namespace imin_app
