// CityFlow conformance: the `cityflow` driver with ideal dynamics on CityFlow's own inputs against what CityFlow
// 81ee0f4 gives (interval 1 s, lane change off, the roadnet's fixed phase times).
// - On CityFlow's example, point by point against CityFlow's own recorded output (data/cityflow_reference/): every
//   running vehicle's drivable, distance on it and speed after each of the first 300 steps, and every vehicle's
//   entry and exit over 3,600 steps.
// - On Hangzhou 4x4, three aggregates of a 3,600 s run that CityFlow printed (reference/cityflow-notes.md): vehicles
//   entered, vehicles left, mean travel time; CityFlow's per-vehicle output for Hangzhou is not recorded.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "kernel/model_builder.hpp"
#include "kernel/simulator.hpp"
#include "kernel/spec/scenario_catalog.hpp"
#include "support/test_files.hpp"

namespace kernel {
namespace {

Model cityflow_model(const std::string& dataset, int steps) {
  Expected<spec::ScenarioSpec> scenario = spec::load_scenario(dataset);
  EXPECT_TRUE(scenario.ok()) << scenario.error().message;
  ModelOptions options;
  options.duration_ms = std::int64_t{steps} * 1000;
  options.driver = DriverKind::cityflow;
  options.use_signal_plan = false;  // the roadnet's own fixed phase times
  Expected<Model> model = build_model(scenario.value(), options);
  EXPECT_TRUE(model.ok()) << model.error().message;
  return std::move(model).value();
}

std::string vehicle_id(const Model& model, std::uint32_t ordinal) {
  const Spawn& s = model.spawns[ordinal];
  return "flow_" + std::to_string(s.flow) + "_" + std::to_string(s.index_in_flow);
}

// The rows of a reference CSV after its header, split at commas.
std::vector<std::vector<std::string>> csv_rows(const std::string& relative, const std::string& header) {
  std::istringstream text(imin_test::read_data_file(relative));
  std::string line;
  std::getline(text, line);
  EXPECT_EQ(line, header) << relative;
  std::vector<std::vector<std::string>> rows;
  while (std::getline(text, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(std::move(cells));
  }
  return rows;
}

// A vehicle after a step: where it is and how fast it goes.
struct PointAfterStep {
  std::string drivable;
  double distance_m = 0.0;
  double speed_mps = 0.0;
};

// How our points after each step compare with CityFlow's.
struct PointComparison {
  std::size_t reference = 0;        // CityFlow's points
  std::size_t ours = 0;             // our points
  std::size_t exact = 0;            // same vehicle and second: same drivable, distance and speed within 1 cm, 1 cm/s
  std::size_t other_drivable = 0;   // same vehicle and second, another drivable
  std::size_t off_on_drivable = 0;  // same vehicle, second and drivable, distance or speed off
  std::size_t missing = 0;          // CityFlow has it, we have no vehicle there at that second
  std::int64_t first_differing_s = -1;
  std::string first_differing;  // the vehicle of the first point that is not exact
};

PointComparison compare_first_300_steps() {
  const Model model = cityflow_model("cityflow_example", 300);
  Simulator simulator(model);
  State state(model);
  std::map<std::pair<std::int64_t, std::string>, PointAfterStep> ours;
  for (std::int64_t t = 1; t <= 300; ++t) {
    simulator.step(state, nullptr);
    for (std::uint32_t i = 0; i < state.counters().running; ++i) {
      ours[{t, vehicle_id(model, state.ordinal()[i])}] = {model.drivables[state.drivable()[i]].id, state.position_m(i),
                                                          state.speed_mps()[i]};
    }
  }
  PointComparison c;
  c.ours = ours.size();
  for (const auto& row :
       csv_rows("cityflow_reference/example_1x1_points_300s.csv", "t,vehicle_id,drivable,distance_m,speed_mps")) {
    EXPECT_EQ(row.size(), 5u);
    ++c.reference;
    const std::int64_t t = std::stoll(row[0]);
    const auto it = ours.find({t, row[1]});
    bool exact = false;
    if (it == ours.end()) {
      ++c.missing;
    } else if (it->second.drivable != row[2]) {
      ++c.other_drivable;
    } else if (std::abs(it->second.distance_m - std::stod(row[3])) > 0.01 ||
               std::abs(it->second.speed_mps - std::stod(row[4])) > 0.01) {
      ++c.off_on_drivable;
    } else {
      exact = true;
      ++c.exact;
    }
    if (!exact && (c.first_differing_s < 0 || t < c.first_differing_s)) {
      c.first_differing_s = t;
      c.first_differing = row[1];
    }
  }
  std::printf(
      "CityFlow example, first 300 s: %zu of CityFlow's %zu points exact (1 cm, 1 cm/s); other drivable %zu, "
      "off on the same drivable %zu, missing %zu; ours %zu; first difference t = %lld (%s)\n",
      c.exact, c.reference, c.other_drivable, c.off_on_drivable, c.missing, c.ours,
      static_cast<long long>(c.first_differing_s), c.first_differing.c_str());
  return c;
}

TEST(CityflowConformance, ExampleReproducesEveryPointOfCityFlowsFirst300Steps) {
  const PointComparison c = compare_first_300_steps();
  ASSERT_EQ(c.reference, 46764u);
  EXPECT_EQ(c.ours, c.reference) << "vehicle-steps over the first 300 steps";
  // Measured 2026-12-16: every point (46,764 of 46,764).
  EXPECT_EQ(c.exact, c.reference) << "first differing point at t = " << c.first_differing_s << " s, "
                                  << c.first_differing;
}

// Travel times as CityFlow's recording defines them: a vehicle enters at the first second it is listed after a
// step and leaves at the first second it is no longer listed.
TEST(CityflowConformance, ExampleTravelTimesPerVehicleOver3600Steps) {
  const Model model = cityflow_model("cityflow_example", 3600);
  Simulator simulator(model);
  State state(model);
  std::map<std::string, std::pair<std::int64_t, std::int64_t>> ours;  // id -> (enter s, leave s or -1)
  std::vector<std::uint8_t> seen(model.spawns.size(), 0);
  for (std::int64_t t = 1; t <= 3600; ++t) {
    simulator.step(state, nullptr);
    for (std::uint32_t i = 0; i < state.counters().running; ++i) {
      const std::uint32_t o = state.ordinal()[i];
      if (seen[o] == 0) ours[vehicle_id(model, o)] = {t, -1};
      seen[o] = 1;
    }
    for (std::uint32_t o = 0; o < model.spawns.size(); ++o) {
      if (seen[o] == 1 && state.status()[o] == VehicleStatus::finished) {
        seen[o] = 2;
        ours[vehicle_id(model, o)].second = t;
        // Our own record of the trip (entry at the start of the entering step, exit at the end of the leaving
        // step) spans the same time as CityFlow's listing.
        EXPECT_EQ(state.exit_ms()[o] - state.entry_ms()[o], (t - ours[vehicle_id(model, o)].first) * 1000)
            << vehicle_id(model, o);
      }
    }
  }
  std::size_t reference = 0, same_enter = 0, same_leave = 0, both_left = 0;
  std::uint64_t reference_vehicle_steps = 0;              // each vehicle is counted after every step it is listed
  std::map<std::int64_t, std::size_t> travel_difference;  // ours - CityFlow's, seconds -> vehicles
  std::int64_t worst = 0;
  for (const auto& row : csv_rows("cityflow_reference/example_1x1_vehicles_3600s.csv", "vehicle_id,enter_s,leave_s")) {
    ASSERT_EQ(row.size(), 3u);
    ++reference;
    const auto it = ours.find(row[0]);
    if (it == ours.end()) continue;
    const std::int64_t enter = std::llround(std::stod(row[1]));
    const std::int64_t leave = row[2].empty() ? -1 : std::llround(std::stod(row[2]));
    reference_vehicle_steps += static_cast<std::uint64_t>((leave < 0 ? 3601 : leave) - enter);
    same_enter += it->second.first == enter ? 1 : 0;
    same_leave += it->second.second == leave ? 1 : 0;
    if (leave >= 0 && it->second.second >= 0) {
      ++both_left;
      const std::int64_t d = (it->second.second - it->second.first) - (leave - enter);
      ++travel_difference[d];
      worst = std::max(worst, std::abs(d));
    }
  }
  std::printf(
      "CityFlow example, 3,600 s: %zu vehicles (ours %zu); same entry %zu, same exit %zu; of %zu that left in "
      "both, travel time differences (s: vehicles):",
      reference, ours.size(), same_enter, same_leave, both_left);
  for (const auto& [d, n] : travel_difference) std::printf(" %lld: %zu", static_cast<long long>(d), n);
  std::printf("\n  vehicle-steps: ours %llu, CityFlow's %llu\n",
              static_cast<unsigned long long>(state.counters().vehicle_steps),
              static_cast<unsigned long long>(reference_vehicle_steps));
  ASSERT_EQ(reference, 8558u);
  EXPECT_EQ(ours.size(), reference);
  // Every entry, exit and travel time CityFlow's, since positions are kept in CityFlow's arithmetic (issue 26;
  // before, 202 entries and 148 travel times were a second off, from t = 322 s on: docs/KERNEL.md).
  const std::size_t exact_travel = travel_difference.count(0) == 0 ? 0 : travel_difference.at(0);
  EXPECT_EQ(same_leave, reference);
  EXPECT_EQ(same_enter, reference);
  EXPECT_EQ(exact_travel, both_left);
  EXPECT_EQ(worst, 0);
  const auto vehicle_steps = static_cast<std::int64_t>(state.counters().vehicle_steps);
  EXPECT_EQ(vehicle_steps, static_cast<std::int64_t>(reference_vehicle_steps));
}

// The per-second digests of data/cityflow_reference/<name>_digests_3600s.txt: after step t, the running vehicles
// and the FNV-1a of their lines "<id> <drivable> <distance %a> <speed %a>\n" in id order, as CityFlow printed them.
struct SecondDigest {
  std::size_t vehicles = 0;
  std::uint64_t fnv1a = 0;
};

std::vector<SecondDigest> digests_of_our_hour(const std::string& dataset) {
  const Model model = cityflow_model(dataset, 3600);
  Simulator simulator(model);
  State state(model);
  std::vector<SecondDigest> out;
  std::vector<std::string> lines;
  // IMIN_HOUR_LINES=<file>: also writes every line, with its second, to compare with CityFlow's own (PROVENANCE).
  const char* lines_path = std::getenv("IMIN_HOUR_LINES");
  FILE* all_lines = lines_path != nullptr ? std::fopen(lines_path, "w") : nullptr;
  for (int t = 1; t <= 3600; ++t) {
    simulator.step(state, nullptr);
    lines.clear();
    for (std::uint32_t i = 0; i < state.counters().running; ++i) {
      char line[256];
      std::snprintf(line, sizeof line, "%s %s %a %a\n", vehicle_id(model, state.ordinal()[i]).c_str(),
                    model.drivables[state.drivable()[i]].id.c_str(), state.position_m(i), state.speed_mps()[i]);
      lines.emplace_back(line);
    }
    std::sort(lines.begin(), lines.end());  // a space sorts before every id character: id order
    std::uint64_t h = 1469598103934665603ull;
    for (const std::string& line : lines) {
      if (all_lines != nullptr) std::fprintf(all_lines, "%d %s", t, line.c_str());
      for (const char c : line) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    }
    out.push_back({lines.size(), h});
  }
  if (all_lines != nullptr) std::fclose(all_lines);
  return out;
}

// The hour against CityFlow's own: every second, every running vehicle's drivable, distance and speed CityFlow's to
// the last bit (and so CityFlow's vehicle count).
void expect_cityflows_hour(const std::string& dataset, const std::string& reference) {
  const std::vector<SecondDigest> ours = digests_of_our_hour(dataset);
  std::istringstream text(imin_test::read_data_file(reference));
  std::size_t seconds = 0, equal = 0, same_count = 0;
  long long first_differing = -1;
  for (std::string line; std::getline(text, line);) {
    if (line.empty() || line[0] == '#') continue;
    long long t = 0;
    std::size_t vehicles = 0;
    char hex[17] = {};
    ASSERT_EQ(std::sscanf(line.c_str(), "%lld %zu %16s", &t, &vehicles, hex), 3) << reference << ": " << line;
    ASSERT_EQ(t, static_cast<long long>(seconds + 1)) << reference;
    const SecondDigest& mine = ours[seconds++];
    same_count += mine.vehicles == vehicles ? 1 : 0;
    if (mine.vehicles == vehicles && mine.fnv1a == std::stoull(hex, nullptr, 16)) {
      ++equal;
    } else if (first_differing < 0) {
      first_differing = t;
    }
  }
  std::printf(
      "%s, 3,600 s: %zu of %zu seconds with every point CityFlow's to the last bit (drivable, distance, "
      "speed); %zu with CityFlow's vehicle count; first difference t = %lld\n",
      dataset.c_str(), equal, seconds, same_count, first_differing);
  EXPECT_EQ(seconds, 3600u);
  EXPECT_EQ(same_count, seconds);
  EXPECT_EQ(equal, seconds) << "first difference at t = " << first_differing << " s";
}

TEST(CityflowConformance, ExampleEveryPointOfTheHourIsCityFlowsToTheLastBit) {
  expect_cityflows_hour("cityflow_example", "cityflow_reference/example_1x1_digests_3600s.txt");
}

TEST(CityflowConformance, Hangzhou4x4EveryPointOfTheHourIsCityFlowsToTheLastBit) {
  expect_cityflows_hour("hangzhou_4x4", "cityflow_reference/hangzhou_4x4_digests_3600s.txt");
}

// Hangzhou 4x4: CityFlow's aggregates of one hour, reproduced exactly (they are counts and a mean).
TEST(CityflowConformance, Hangzhou4x4AggregatesMatchCityFlow) {
  const Model model = cityflow_model("hangzhou_4x4", 3600);
  Simulator simulator(model);
  State state(model);
  for (int step = 0; step < 3600; ++step) simulator.step(state, nullptr);
  const StateCounters& c = state.counters();
  const double mean_travel_s = c.finished == 0 ? 0.0 : c.finished_travel_ms / 1000.0 / c.finished;
  std::printf("hangzhou_4x4: entered %u, left %u, mean travel %.2f s, vehicle-steps %llu\n", c.entered, c.finished,
              mean_travel_s, static_cast<unsigned long long>(c.vehicle_steps));
  EXPECT_EQ(c.entered, 2946u);
  EXPECT_EQ(c.finished, 2508u);
  EXPECT_NEAR(mean_travel_s, 513.8, 0.05);  // CityFlow printed one decimal
  EXPECT_EQ(c.vehicle_steps, 1504747u);
}

}  // namespace
}  // namespace kernel
