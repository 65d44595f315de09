// Reading expert trajectories: a run's own dense points, written as `imin simulate` writes them and read back,
// land on the same route distance (laps included on the ring, lane links included at the intersection) with the
// same features the kernel computed; every refusal names the file, the row, the column and what was expected.
#include "formats/expert_csv.hpp"

#include <gtest/gtest.h>

#include <map>

#include "formats/trajectory_csv.hpp"
#include "kernel/observation_features.hpp"
#include "kernel/sim/sim_fixtures.hpp"
#include "support/test_files.hpp"

namespace {

struct Writer final : kernel::ObservationSink {
  const kernel::Model& model;
  std::string text = std::string(imin_app::kTrajectoryHeader) + "\n";
  std::vector<kernel::DensePoint> points;
  explicit Writer(const kernel::Model& m) : model(m) {}
  void on_point(const kernel::DensePoint& p) override {
    imin_app::append_trajectory_row(model, p, text);
    points.push_back(p);
  }
  void on_exit(std::uint32_t, std::int64_t, std::int64_t) override {}
};

void expect_round_trip(const char* scenario, kernel::DriverKind driver, int seconds) {
  const kernel::Model model = imin_test::model_of(scenario, driver, seconds);
  kernel::Simulator simulator(model);
  kernel::State state(model);
  Writer writer(model);
  for (int k = 0; k < seconds; ++k) simulator.step(state, &writer);
  const kernel::Expected<learner::ExpertTrajectories> read =
      imin_app::parse_expert_csv(writer.text, "dense.csv", model);
  ASSERT_TRUE(read.ok()) << read.error().message;
  ASSERT_EQ(read.value().points.size(), writer.points.size());
  std::map<std::pair<std::uint32_t, std::int64_t>, const kernel::DensePoint*> written;
  for (const kernel::DensePoint& p : writer.points) written[{p.ordinal, p.time_ms}] = &p;
  double worst = 0.0;
  for (const learner::ExpertPoint& e : read.value().points) {
    const kernel::DensePoint& p = *written.at({e.ordinal, e.time_ms});
    worst = std::max(worst, std::fabs(e.route_m - p.route_m));
    ASSERT_EQ(e.speed_mps, p.speed_mps);
    ASSERT_EQ(e.next_speed_mps, p.next_speed_mps);
    float features[kernel::kFeatureCount];
    kernel::observation_features(model, p, features);
    for (int f = 0; f < kernel::kFeatureCount; ++f) ASSERT_EQ(e.features[f], features[f]) << "feature " << f;
  }
  EXPECT_LT(worst, 1e-9) << scenario;
  for (std::size_t k = 1; k < read.value().points.size(); ++k) {
    const learner::ExpertPoint& a = read.value().points[k - 1];
    const learner::ExpertPoint& b = read.value().points[k];
    ASSERT_TRUE(a.ordinal < b.ordinal || (a.ordinal == b.ordinal && a.time_ms < b.time_ms));
  }
}

TEST(ExpertCsv, ARunsOwnPointsLandOnTheSameRouteDistanceOnTheRing) {
  expect_round_trip("ring", kernel::DriverKind::idm, 120);  // several laps
}

TEST(ExpertCsv, ARunsOwnPointsLandOnTheSameRouteDistanceAtTheIntersection) {
  expect_round_trip("intersection", kernel::DriverKind::cityflow, 200);
}

TEST(ExpertCsv, ThePapersLaDataLandsOnTheLaRoutes) {
  kernel::ModelOptions options;
  options.cityflow_version = kernel::CityflowVersion::v2019;
  const kernel::Model model = imin_test::model_of("la_1x4", kernel::DriverKind::cityflow, 300, options);
  for (const char* file : {"dense.csv", "sparse.csv"}) {
    const std::string text = imin_test::read_data_file(std::string("imingail_paper/la_1x4/") + file);
    ASSERT_FALSE(text.empty());
    const kernel::Expected<learner::ExpertTrajectories> read = imin_app::parse_expert_csv(text, file, model);
    ASSERT_TRUE(read.ok()) << read.error().message;
    if (std::string(file) == "dense.csv") {
      EXPECT_EQ(read.value().points.size(), 23009u);
    }
    // Along each vehicle's route the distance never falls.
    for (std::size_t k = 1; k < read.value().points.size(); ++k) {
      const learner::ExpertPoint& a = read.value().points[k - 1];
      const learner::ExpertPoint& b = read.value().points[k];
      if (a.ordinal == b.ordinal) {
        ASSERT_GE(b.route_m, a.route_m - 1e-9) << file << " vehicle " << a.ordinal;
      }
    }
  }
}

std::string refusal(const std::string& body) {
  static const kernel::Model model = imin_test::model_of("intersection", kernel::DriverKind::cityflow, 60);
  const kernel::Expected<learner::ExpertTrajectories> r =
      imin_app::parse_expert_csv(std::string(imin_app::kTrajectoryHeader) + "\n" + body, "x.csv", model);
  return r.ok() ? "accepted" : r.error().message;
}

// A valid row of the intersection's first flow vehicle, with `t` and `lane`.
std::string row(const std::string& vehicle, const std::string& t, const std::string& lane) {
  return vehicle + "," + t + "," + lane + ",1,5,10,16.67,0,290,1,0,20,1000,6\n";
}

TEST(ExpertCsv, EveryRefusalNamesTheFileRowAndColumn) {
  static const kernel::Model model = imin_test::model_of("intersection", kernel::DriverKind::cityflow, 60);
  const std::string vehicle = imin_app::vehicle_id(model, 0);
  const std::uint32_t first_lane = model.path_drivables[model.paths[model.spawns[0].path].first];
  const std::string lane = model.drivables[first_lane].id;
  ASSERT_EQ(refusal(row(vehicle, "1", lane) + row(vehicle, "2", lane)), "accepted");

  EXPECT_EQ(imin_app::parse_expert_csv("vehicle,t\n", "x.csv", model)
                .error()
                .message.rfind("x.csv: row 1: header 'vehicle,t'; expected 'vehicle_id,t_s,", 0),
            0u);
  EXPECT_EQ(refusal(""), "x.csv: no rows after the header; expected at least one driving point");
  EXPECT_EQ(
      imin_app::parse_expert_csv("", "x.csv", model).error().message.rfind("x.csv: empty; expected the header", 0), 0u);
  EXPECT_EQ(refusal(vehicle + ",1," + lane + ",1\n"), "x.csv: row 2: 4 cells; expected 14");
  EXPECT_EQ(refusal(row(vehicle, "abc", lane)), "x.csv: row 2, column t_s: 'abc'; expected a finite number");
  EXPECT_EQ(refusal(row(vehicle, "inf", lane)), "x.csv: row 2, column t_s: 'inf'; expected a finite number");
  EXPECT_EQ(refusal(row(vehicle, "nan", lane)), "x.csv: row 2, column t_s: 'nan'; expected a finite number");
  EXPECT_EQ(refusal(row("flow_99_7", "1", lane)),
            "x.csv: row 2, column vehicle_id: 'flow_99_7' is not a vehicle the scenario spawns");
  EXPECT_EQ(refusal(row(vehicle, "1", "road_9_9_9_0")),
            "x.csv: row 2, column lane_id: 'road_9_9_9_0' is not a lane of the scenario");
  EXPECT_EQ(refusal(row(vehicle, "2", lane) + row(vehicle, "2", lane)),
            "x.csv: row 3, column t_s: 2 for " + vehicle + "; expected a time after its previous row's 2.000000");
  EXPECT_EQ(refusal(row(vehicle, "2", lane) + row(vehicle, "1", lane)),
            "x.csv: row 3, column t_s: 1 for " + vehicle + "; expected a time after its previous row's 2.000000");
  std::string bad_interval = row(vehicle, "1", lane);
  bad_interval.replace(bad_interval.find(lane) + lane.size(), 3, ",2,");
  EXPECT_EQ(refusal(bad_interval), "x.csv: row 2, column interval_s: 2; expected the scenario's interval 1.000 s");
  // A lane of the scenario that this vehicle's route never takes.
  std::string elsewhere;
  for (std::uint32_t d = 0; d < model.lane_count && elsewhere.empty(); ++d) {
    bool on_route = false;
    const kernel::Path& path = model.paths[model.spawns[0].path];
    for (std::uint32_t k = 0; k < path.count; ++k) {
      on_route = on_route || model.drivables[model.path_drivables[path.first + k]].road == model.drivables[d].road;
    }
    if (!on_route) elsewhere = model.drivables[d].id;
  }
  ASSERT_FALSE(elsewhere.empty());
  EXPECT_EQ(refusal(row(vehicle, "1", elsewhere)),
            "x.csv: row 2, column lane_id: '" + elsewhere + "' is not on the route of " + vehicle);
}

}  // namespace
