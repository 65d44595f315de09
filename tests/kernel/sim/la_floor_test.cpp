// The LA floor: the paper's LA 1x4 expert (data/imingail_paper/la_1x4/dense.csv) was made by an older CityFlow
// driving the same roadnet, flow and signal plan. Our `cityflow` driver on the same inputs gives the error floor
// that any learned model is measured against (docs/LA_FLOOR.md). Recorded here so that it can only get better:
// RMSE of route position (DESIGN.md section 6: mean over seconds of the RMSE over vehicles present) and of speed,
// over the (vehicle, second) points both runs have.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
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

class RouteRecorder final : public ObservationSink {
 public:
  explicit RouteRecorder(const Model& model) : model_(model) {}
  void on_point(const DensePoint& p) override {
    points_[{id_of(model_, p.ordinal), p.time_ms / 1000}] = {p.route_m, p.speed_mps};
    lanes_[{id_of(model_, p.ordinal), p.time_ms / 1000}] = model_.drivables[p.drivable].id;
  }
  void on_exit(std::uint32_t, std::int64_t, std::int64_t) override {}
  std::map<std::pair<std::string, std::int64_t>, std::pair<double, double>> points_;
  std::map<std::pair<std::string, std::int64_t>, std::string> lanes_;

 private:
  const Model& model_;
};

TEST(LaFloor, OurCityflowDriverAgainstThePapersLaExpert) {
  const Model model = imin_test::model_of("la_1x4", DriverKind::cityflow, 300);
  Simulator simulator(model);
  State state(model);
  RouteRecorder recorder(model);
  for (int k = 0; k < 300; ++k) simulator.step(state, &recorder);
  // Where each road starts on each vehicle's path, to turn the expert's (lane, position) into a route distance.
  std::map<std::string, std::map<std::string, double>> road_start;
  for (std::uint32_t o = 0; o < model.spawns.size(); ++o) {
    const Path& path = model.paths[model.spawns[o].path];
    auto& starts = road_start[id_of(model, o)];
    for (std::uint32_t k = 0; k < path.count; ++k) {
      const std::uint32_t d = model.path_drivables[path.first + k];
      if (!model.is_link(d)) starts[model.road_ids[model.drivables[d].road]] = model.path_start_m[path.first + k];
    }
  }
  std::istringstream expert(imin_test::read_data_file("imingail_paper/la_1x4/dense.csv"));
  std::string line;
  std::getline(expert, line);
  std::map<std::int64_t, std::pair<double, int>> per_second;
  double speed_sum = 0.0;
  std::size_t matched = 0, rows = 0, same_lane = 0;
  while (std::getline(expert, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 14u) << line;
    ++rows;
    const std::int64_t t = std::llround(std::stod(cells[1]));
    const auto ours = recorder.points_.find({cells[0], t});
    const std::string road = cells[2].substr(0, cells[2].rfind('_'));
    const auto& starts = road_start[cells[0]];
    if (ours == recorder.points_.end() || starts.count(road) == 0) continue;
    const double dx = ours->second.first - (starts.at(road) + std::stod(cells[5]));
    per_second[t].first += dx * dx;
    ++per_second[t].second;
    const double dv = ours->second.second - std::stod(cells[4]);
    speed_sum += dv * dv;
    ++matched;
    same_lane += recorder.lanes_.at({cells[0], t}) == cells[2] ? 1 : 0;
  }
  double position_km = 0.0;
  for (const auto& [t, sums] : per_second) position_km += std::sqrt(sums.first / sums.second) / 1000.0;
  position_km /= static_cast<double>(per_second.size());
  const double speed_mps = std::sqrt(speed_sum / static_cast<double>(matched));
  std::printf("LA floor: %zu of %zu expert points matched, %zu of them on the same lane; RMSE position %.4f km, "
              "RMSE speed %.3f m/s\n", matched, rows, same_lane, position_km, speed_mps);
  EXPECT_GT(matched, rows * 8 / 10);
  // Recorded 2026-12-13: 0.2457 km and 7.356 m/s. Small changes of the kernel may move these; a rise above
  // these bounds means the kernel drifted away from CityFlow.
  EXPECT_LT(position_km, 0.26);
  EXPECT_LT(speed_mps, 7.8);
}

}  // namespace
}  // namespace kernel
