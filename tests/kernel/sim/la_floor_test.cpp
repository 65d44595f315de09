// The paper's LA 1x4 expert (data/imingail_paper/la_1x4/dense.csv) against our `cityflow` driver on the same
// roadnet, flow and signal plan, with each CityFlow version's rules (docs/LA_FLOOR.md):
// - point by point: the share of the expert's 23,009 points we reproduce exactly (same lane, position within
//   1 cm, speed within 1 cm/s);
// - lanes: each vehicle's first lane, and its lane on every later road (the road-to-road lane choices);
// - the oracle floor of DESIGN.md section 6: RMSE of route position (mean over seconds of the RMSE over vehicles
//   present) and of speed, over the (vehicle, second) points both runs have.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sim_fixtures.hpp"
#include "support/test_files.hpp"

namespace kernel {
namespace {

std::string id_of(const Model& model, std::uint32_t ordinal) {
  const Spawn& s = model.spawns[ordinal];
  return "flow_" + std::to_string(s.flow) + "_" + std::to_string(s.index_in_flow);
}

struct OurPoint {
  std::string lane;
  double route_m = 0.0;
  double position_m = 0.0;
  double speed_mps = 0.0;
};

class PointRecorder final : public ObservationSink {
 public:
  explicit PointRecorder(const Model& model) : model_(model) {}
  void on_point(const DensePoint& p) override {
    points[{id_of(model_, p.ordinal), p.time_ms / 1000}] = {model_.drivables[p.drivable].id, p.route_m, p.position_m,
                                                            p.speed_mps};
  }
  void on_exit(std::uint32_t, std::int64_t, std::int64_t) override {}
  std::map<std::pair<std::string, std::int64_t>, OurPoint> points;

 private:
  const Model& model_;
};

struct ExpertPoint {
  std::string vehicle;
  std::int64_t t = 0;
  std::string lane;
  double speed_mps = 0.0;
  double position_m = 0.0;
};

std::vector<ExpertPoint> la_expert() {
  std::istringstream expert(imin_test::read_data_file("imingail_paper/la_1x4/dense.csv"));
  std::string line;
  std::getline(expert, line);
  std::vector<ExpertPoint> rows;
  while (std::getline(expert, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    EXPECT_EQ(cells.size(), 14u) << line;
    rows.push_back({cells[0], std::llround(std::stod(cells[1])), cells[2], std::stod(cells[4]), std::stod(cells[5])});
  }
  return rows;
}

std::string road_of(const std::string& lane) { return lane.substr(0, lane.rfind('_')); }

// How one version's run compares with the expert.
struct LaComparison {
  std::size_t expert_points = 0, matched = 0, exact = 0, same_lane = 0;
  std::size_t vehicles = 0, first_lane_agree = 0, lane_choices = 0, lane_choices_agree = 0;
  double rmse_position_km = 0.0, rmse_speed_mps = 0.0;
};

// Where each vehicle's trajectory first leaves the expert's, by the situation it was in the second before (as
// the expert has it), with the expert points from there on: the classes of docs/LA_FLOOR.md.
void print_first_divergences(
    const std::map<std::string, std::map<std::int64_t, std::pair<ExpertPoint, bool>>>& by_vehicle) {
  std::map<std::string, std::int64_t> first_bad;
  for (const auto& [vehicle, points] : by_vehicle) {
    for (const auto& [t, point] : points) {
      if (!point.second) {
        first_bad[vehicle] = t;
        break;
      }
    }
  }
  std::map<std::pair<std::int64_t, std::string>, std::vector<std::pair<double, std::string>>> on_lane;
  for (const auto& [vehicle, points] : by_vehicle) {
    for (const auto& [t, point] : points) on_lane[{t, point.first.lane}].emplace_back(point.first.position_m, vehicle);
  }
  const auto diverged_by = [&](const std::string& vehicle, std::int64_t t) {
    const auto it = first_bad.find(vehicle);
    return it != first_bad.end() && it->second <= t;
  };
  std::map<std::string, std::pair<std::size_t, std::size_t>> classes;  // class -> (vehicles, points lost)
  for (const auto& [vehicle, t] : first_bad) {
    const auto& points = by_vehicle.at(vehicle);
    std::size_t lost = 0;
    for (auto it = points.find(t); it != points.end(); ++it) ++lost;
    std::string name;
    const auto before = points.find(t - 1);
    if (points.begin()->first == t) {
      bool cascade = false;
      for (const auto& [position, other] : on_lane[{t - 1, points.at(t).first.lane}])
        cascade |= diverged_by(other, t - 1);
      name = cascade ? "entry, after an earlier vehicle of its lane diverged" : "entry, first point";
    } else if (before == points.end()) {
      name = "first point after a lane link (the data has no link points)";
    } else {
      const ExpertPoint& p = before->second.first;
      std::string leader;
      double nearest = HUGE_VAL;
      for (const auto& [position, other] : on_lane[{t - 1, p.lane}]) {
        if (position > p.position_m && position < nearest) {
          nearest = position;
          leader = other;
        }
      }
      if (!leader.empty() && diverged_by(leader, t)) {
        name = "behind a leader that diverged";
      } else if (p.speed_mps < 0.01) {
        name = leader.empty() ? "standing first at the stop line" : "standing in a queue";
      } else {
        name = "moving on a lane";
      }
    }
    ++classes[name].first;
    classes[name].second += lost;
  }
  for (const auto& [name, count] : classes) {
    std::printf("  first divergence %s: %zu vehicles, %zu expert points from there on\n", name.c_str(), count.first,
                count.second);
  }
}

// A run of `scenario` with the `cityflow` driver and `version`'s rules over `steps` seconds, its dense points
// (state at the start of each step) by (vehicle, second).
struct RecordedRun {
  Model model;
  std::map<std::pair<std::string, std::int64_t>, OurPoint> points;
  std::uint64_t collision_interventions = 0;
};

RecordedRun recorded_run(const char* scenario, CityflowVersion version, int steps) {
  ModelOptions options;
  options.cityflow_version = version;
  RecordedRun run{imin_test::model_of(scenario, DriverKind::cityflow, steps, options), {}};
  Simulator simulator(run.model);
  State state(run.model);
  PointRecorder recorder(run.model);
  for (int k = 0; k < steps; ++k) simulator.step(state, &recorder);
  run.points = std::move(recorder.points);
  run.collision_interventions = state.counters().collision_interventions;
  return run;
}

LaComparison compare_with_la_expert(CityflowVersion version, const char* name) {
  const RecordedRun run = recorded_run("la_1x4", version, 300);
  if (version == CityflowVersion::v2019) {
    EXPECT_EQ(run.collision_interventions, 0u) << "the paper's LA expert needs no collision guard";
  }
  const Model& model = run.model;
  // Each vehicle's planned lane per road and where each road starts on its path.
  std::map<std::string, std::map<std::string, std::pair<std::string, double>>> plan;  // id -> road -> (lane, start)
  std::map<std::string, std::string> first_lane;
  for (std::uint32_t o = 0; o < model.spawns.size(); ++o) {
    const Path& path = model.paths[model.spawns[o].path];
    auto& roads = plan[id_of(model, o)];
    for (std::uint32_t k = 0; k < path.count; ++k) {
      const std::uint32_t d = model.path_drivables[path.first + k];
      if (model.is_link(d)) continue;
      roads[model.road_ids[model.drivables[d].road]] = {model.drivables[d].id, model.path_start_m[path.first + k]};
      if (k == 0) first_lane[id_of(model, o)] = model.drivables[d].id;
    }
  }
  LaComparison c;
  std::map<std::int64_t, std::pair<double, int>> per_second;
  std::map<std::string, std::map<std::string, std::string>> expert_lanes;  // id -> road -> lane (first seen)
  std::map<std::string, std::string> expert_first;
  double speed_sum = 0.0;
  std::map<std::string, std::map<std::int64_t, std::pair<ExpertPoint, bool>>> by_vehicle;  // t -> (point, exact)
  for (const ExpertPoint& e : la_expert()) {
    ++c.expert_points;
    by_vehicle[e.vehicle][e.t] = {e, false};
    if (expert_first.count(e.vehicle) == 0) expert_first[e.vehicle] = e.lane;
    expert_lanes[e.vehicle].emplace(road_of(e.lane), e.lane);
    const auto ours = run.points.find({e.vehicle, e.t});
    const auto roads = plan.find(e.vehicle);
    if (ours == run.points.end() || roads == plan.end() || roads->second.count(road_of(e.lane)) == 0) continue;
    ++c.matched;
    const OurPoint& p = ours->second;
    c.same_lane += p.lane == e.lane ? 1 : 0;
    if (p.lane == e.lane && std::abs(p.position_m - e.position_m) <= 0.01 &&
        std::abs(p.speed_mps - e.speed_mps) <= 0.01) {
      ++c.exact;
      by_vehicle[e.vehicle][e.t].second = true;
    }
    const double dx = p.route_m - (roads->second.at(road_of(e.lane)).second + e.position_m);
    per_second[e.t].first += dx * dx;
    ++per_second[e.t].second;
    const double dv = p.speed_mps - e.speed_mps;
    speed_sum += dv * dv;
  }
  for (const auto& [t, sums] : per_second) c.rmse_position_km += std::sqrt(sums.first / sums.second) / 1000.0;
  c.rmse_position_km /= static_cast<double>(per_second.size());
  c.rmse_speed_mps = std::sqrt(speed_sum / static_cast<double>(c.matched));
  for (const auto& [vehicle, lane] : expert_first) {
    ++c.vehicles;
    c.first_lane_agree += first_lane.count(vehicle) != 0 && first_lane.at(vehicle) == lane ? 1 : 0;
    for (const auto& [road, expert_lane] : expert_lanes.at(vehicle)) {
      if (expert_lane == lane) continue;  // the first road is the first lane's
      ++c.lane_choices;
      const auto ours = plan.find(vehicle);
      c.lane_choices_agree +=
          ours != plan.end() && ours->second.count(road) != 0 && ours->second.at(road).first == expert_lane ? 1 : 0;
    }
  }
  print_first_divergences(by_vehicle);
  std::printf(
      "LA 1x4 with CityFlow %s: %zu of %zu expert points exact (lane, 1 cm, 1 cm/s); %zu matched by (vehicle, "
      "second), %zu of them on the same lane; first lanes %zu of %zu, lane choices %zu of %zu; RMSE position "
      "%.4f km, RMSE speed %.3f m/s\n",
      name, c.exact, c.expert_points, c.matched, c.same_lane, c.first_lane_agree, c.vehicles, c.lane_choices_agree,
      c.lane_choices, c.rmse_position_km, c.rmse_speed_mps);
  return c;
}

TEST(LaFloor, CurrentCityflowAgainstThePapersLaExpert) {
  const LaComparison c = compare_with_la_expert(CityflowVersion::current, "81ee0f4 (current)");
  EXPECT_EQ(c.expert_points, 23009u);
  EXPECT_GT(c.matched, c.expert_points * 8 / 10);
  // Recorded 2026-12-13: 0.2457 km and 7.356 m/s; a rise above these bounds means the kernel drifted away from
  // CityFlow 81ee0f4, whose rules differ from the expert's.
  EXPECT_LT(c.rmse_position_km, 0.26);
  EXPECT_LT(c.rmse_speed_mps, 7.8);
}

// The 2019 build itself, run as the paper's environment ran it (data/paper_cityflow_reference/, made by
// tools/paper-cityflow-oracle): every running vehicle after each step, lane links included. The share of its
// points our 2019 rules reproduce exactly (same lane, or on a lane link; 1 cm; 1 cm/s), and the first second with
// a difference.
std::pair<std::size_t, std::size_t> points_of_the_2019_build(const char* scenario, int steps, const char* file) {
  ModelOptions options;
  options.cityflow_version = CityflowVersion::v2019;
  const Model model = imin_test::model_of(scenario, DriverKind::cityflow, steps, options);
  Simulator simulator(model);
  State state(model);
  std::map<std::pair<std::string, std::int64_t>, OurPoint> ours;
  for (std::int64_t t = 1; t <= steps; ++t) {
    simulator.step(state, nullptr);
    for (std::uint32_t i = 0; i < state.counters().running; ++i) {
      const std::uint32_t d = state.drivable()[i];
      ours[{id_of(model, state.ordinal()[i]), t}] = {model.is_link(d) ? "LINK" : model.drivables[d].id, 0.0,
                                                     state.position_m(i), state.speed_mps()[i]};
    }
  }
  std::istringstream text(imin_test::read_data_file(file));
  std::string line;
  std::getline(text, line);
  std::size_t rows = 0, exact = 0;
  std::int64_t first_difference = -1;
  while (std::getline(text, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells.size() < 5) {
      ADD_FAILURE() << file << ": " << line;
      continue;
    }
    const std::int64_t t = std::stoll(cells[0]);
    if (t > steps) continue;
    ++rows;
    const auto it = ours.find({cells[1], t});
    if (it != ours.end() && it->second.lane == cells[2] &&
        std::abs(it->second.position_m - std::stod(cells[3])) <= 0.01 &&
        std::abs(it->second.speed_mps - std::stod(cells[4])) <= 0.01) {
      ++exact;
    } else if (first_difference < 0 || t < first_difference) {
      first_difference = t;
    }
  }
  std::printf(
      "%s with CityFlow 2019: %zu of the 2019 build's %zu points exact (lane or link, 1 cm, 1 cm/s); first "
      "difference at t = %lld s\n",
      scenario, exact, rows, static_cast<long long>(first_difference));
  return {exact, rows};
}

// The reference runs of the 2019 build against the paper's own files, as data/PROVENANCE.md records them: LA
// 23,001 of the 23,009 dense points exact; every Hangzhou sparse point; the Hangzhou lane points over t < 500 s
// exactly the paper's Table 1 count, 87,739 points of 425 vehicles.
TEST(LaFloor, The2019BuildsReferenceRunsReproduceThePapersData) {
  const auto table = [](const char* file) {
    std::map<std::pair<std::string, std::int64_t>, OurPoint> points;
    std::istringstream text(imin_test::read_data_file(file));
    std::string line;
    std::getline(text, line);
    while (std::getline(text, line)) {
      std::vector<std::string> cells;
      std::stringstream row(line);
      for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
      points[{cells[1], std::stoll(cells[0])}] = {cells[2], 0.0, std::stod(cells[3]), std::stod(cells[4])};
    }
    return points;
  };
  const auto exact_share = [](const auto& points, const char* file, std::size_t* rows) {
    std::istringstream text(imin_test::read_data_file(file));
    std::string line;
    std::getline(text, line);
    std::size_t exact = 0;
    *rows = 0;
    while (std::getline(text, line)) {
      std::vector<std::string> cells;
      std::stringstream row(line);
      for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
      ++*rows;
      const auto it = points.find({cells[0], std::llround(std::stod(cells[1]))});
      exact += it != points.end() && it->second.lane == cells[2] &&
                       std::abs(it->second.position_m - std::stod(cells[5])) <= 0.01 &&
                       std::abs(it->second.speed_mps - std::stod(cells[4])) <= 0.01
                   ? 1
                   : 0;
    }
    return exact;
  };
  std::size_t rows = 0;
  const auto la = table("paper_cityflow_reference/la_1x4_env_300s.csv");
  EXPECT_EQ(exact_share(la, "imingail_paper/la_1x4/dense.csv", &rows), 23001u);
  EXPECT_EQ(rows, 23009u);
  const auto hz = table("paper_cityflow_reference/hangzhou_4x4_env_500s.csv");
  EXPECT_EQ(exact_share(hz, "imingail_paper/hangzhou_4x4/sparse.csv", &rows), 1481u);
  std::size_t lane_points = 0;
  std::set<std::string> vehicles;
  for (const auto& [key, point] : hz) {
    if (point.lane == "LINK" || key.second >= 500) continue;
    ++lane_points;
    vehicles.insert(key.first);
  }
  EXPECT_EQ(lane_points, 87739u);
  EXPECT_EQ(vehicles.size(), 425u);
}

TEST(LaFloor, Cityflow2019AgainstThe2019BuildItself) {
  // Every point of both, lane links included, since the position on a drivable is kept in CityFlow's arithmetic
  // (issue 26; before, LA's lane links differed in 43 points after t = 94 s).
  const auto la = points_of_the_2019_build("la_1x4", 300, "paper_cityflow_reference/la_1x4_env_300s.csv");
  EXPECT_EQ(la.second, 31461u);
  EXPECT_EQ(la.first, la.second);
  const auto hz = points_of_the_2019_build("hangzhou_4x4", 500, "paper_cityflow_reference/hangzhou_4x4_env_500s.csv");
  EXPECT_EQ(hz.second, 90667u);
  EXPECT_EQ(hz.first, hz.second);
}

}  // namespace
}  // namespace kernel

namespace kernel {
namespace {

TEST(LaFloor, Cityflow2019AgainstThePapersLaExpert) {
  const LaComparison c = compare_with_la_expert(CityflowVersion::v2019, "2019");
  // The build-phase rules reproduce every lane the expert drove.
  EXPECT_EQ(c.first_lane_agree, c.vehicles);
  EXPECT_EQ(c.lane_choices_agree, c.lane_choices);
  // The paper's LA expert as the 2019 build gives it here: 23,001 of its 23,009 points, the 8 others (one lane,
  // t = 261-265 s) as the build itself has them, under 0.2 m/s from the paper's (made on the authors' machine);
  // cross-checked point by point against the build's run in ...AgainstThe2019BuildItself. The oracle floor is 0.
  EXPECT_EQ(c.expert_points, 23009u);
  EXPECT_EQ(c.exact, 23001u);
  EXPECT_LT(c.rmse_position_km, 1e-5);
  EXPECT_LT(c.rmse_speed_mps, 1e-2);
}

// The paper's Hangzhou 4x4 sparse points (a subset of the 2019 build's dense run, t = 1..499 s) against our run
// of the same roadnet, flow and signal plan with each version: the share reproduced exactly.
std::size_t hangzhou_sparse_points_reproduced(CityflowVersion version, const char* name) {
  const RecordedRun run = recorded_run("hangzhou_4x4", version, 500);
  if (version == CityflowVersion::v2019) {
    EXPECT_EQ(run.collision_interventions, 0u) << "the paper's Hangzhou expert needs no collision guard";
  }
  std::istringstream sparse(imin_test::read_data_file("imingail_paper/hangzhou_4x4/sparse.csv"));
  std::string line;
  std::getline(sparse, line);
  std::size_t rows = 0, exact = 0;
  while (std::getline(sparse, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells.size() != 14u) {
      ADD_FAILURE() << line;
      continue;
    }
    ++rows;
    const auto ours = run.points.find({cells[0], std::llround(std::stod(cells[1]))});
    if (ours != run.points.end() && ours->second.lane == cells[2] &&
        std::abs(ours->second.position_m - std::stod(cells[5])) <= 0.01 &&
        std::abs(ours->second.speed_mps - std::stod(cells[4])) <= 0.01) {
      ++exact;
    }
  }
  EXPECT_EQ(rows, 1481u);
  std::printf("Hangzhou 4x4 with CityFlow %s: %zu of the paper's %zu sparse points exact (lane, 1 cm, 1 cm/s)\n", name,
              exact, rows);
  return exact;
}

TEST(LaFloor, HangzhouSparsePointsWithEachVersion) {
  const std::size_t current = hangzhou_sparse_points_reproduced(CityflowVersion::current, "81ee0f4 (current)");
  const std::size_t old = hangzhou_sparse_points_reproduced(CityflowVersion::v2019, "2019");
  EXPECT_GT(old, current) << "the 2019 rules should bring the run closer to the build that made the data";
  EXPECT_EQ(old, 1481u) << "every sparse point of the paper's Hangzhou data";
}

}  // namespace
}  // namespace kernel
