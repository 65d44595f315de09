// Tests for kernel/spec/signal_plan: the bundled plans load, and every bad cell is refused with its row and column.
#include "kernel/spec/signal_plan.hpp"

#include <gtest/gtest.h>

#include <string>

#include "kernel/spec/cityflow_roadnet.hpp"
#include "support/test_files.hpp"

namespace {

using imin_test::read_data_file;
using kernel::spec::load_signal_plan;
using kernel::spec::NetworkSpec;

NetworkSpec la_network() {
  auto loaded = kernel::spec::load_cityflow_roadnet(read_data_file("imingail_paper/la_1x4/roadnet.json"), "roadnet.json");
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
  return std::move(loaded).value();
}

TEST(SignalPlan, LoadsTheBundledPlans) {
  const NetworkSpec network = la_network();
  const auto plan = load_signal_plan(read_data_file("imingail_paper/la_1x4/signal_plan.txt"), "plan.txt", network);
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  ASSERT_EQ(plan.value().intersections.size(), 4u);
  EXPECT_EQ(network.intersections[plan.value().intersections[0]].id, "intersection_1_1");
  EXPECT_GE(plan.value().phase_by_second.size(), 300u);
  EXPECT_EQ(plan.value().phase_by_second[0], (std::vector<std::uint32_t>{2, 0, 1, 3}));
  for (const char* folder : {"imingail_paper/hangzhou_4x4", "imingail_paper/hangzhou_1x1_kn_hz"}) {
    auto roadnet = kernel::spec::load_cityflow_roadnet(read_data_file(std::string(folder) + "/roadnet.json"), folder);
    ASSERT_TRUE(roadnet.ok());
    const auto other = load_signal_plan(read_data_file(std::string(folder) + "/signal_plan.txt"), folder, roadnet.value());
    EXPECT_TRUE(other.ok()) << other.error().message;
  }
}

class SignalPlanErrors : public testing::Test {
 protected:
  void expect_refused(const std::string& text, const std::string& message) {
    const auto plan = load_signal_plan(text, "net/plan.txt", network_);
    ASSERT_FALSE(plan.ok()) << "accepted; expected: " << message;
    EXPECT_EQ(plan.error().message, message);
  }
  NetworkSpec network_ = la_network();
};

TEST_F(SignalPlanErrors, RefusesBadHeaders) {
  expect_refused("", "net/plan.txt: row 1, column 1: expected a header of intersection ids, got an empty file");
  expect_refused("intersection_1_1\tintersection_9_9\n0\t0\n",
                 "net/plan.txt: row 1, column 2: unknown intersection id 'intersection_9_9'");
  expect_refused("intersection_1_1\tintersection_1_1\n", "net/plan.txt: row 1, column 2: intersection 'intersection_1_1' is listed twice");
  expect_refused("intersection_1_0\n0\n", "net/plan.txt: row 1, column 1: intersection 'intersection_1_0' is virtual and has no signal");
}

TEST_F(SignalPlanErrors, RefusesBadCells) {
  const std::string header = "intersection_1_1\tintersection_1_2\n";
  expect_refused(header + "0\t1\n2\t\n", "net/plan.txt: row 3, column 2: expected a phase index, got an empty cell");
  expect_refused(header + "0\tx1\n", "net/plan.txt: row 2, column 2: expected a phase index (a whole number >= 0), got 'x1'");
  expect_refused(header + "-1\t0\n", "net/plan.txt: row 2, column 1: expected a phase index (a whole number >= 0), got '-1'");
  expect_refused(header + "0\t1.5\n", "net/plan.txt: row 2, column 2: expected a phase index (a whole number >= 0), got '1.5'");
  expect_refused(header + "0\n", "net/plan.txt: row 2, column 2: expected 2 tab-separated cells, got 1");
  expect_refused(header + "0\t99\n",
                 "net/plan.txt: row 2, column 2: phase 99 does not exist: intersection 'intersection_1_2' has " +
                     std::to_string(network_.intersections[1].phases.size()) + " phases");  // intersection_1_2 is index 1
}

}  // namespace
