// Golden runs: a small `ring` (idm) and `intersection` (cityflow) run, recorded as the state hash every 10 steps
// and the first 200 dense points. Any change to the kernel's numbers shows here, line by line; the files change
// only through tools/regen-golden, with the reason in the commit.
#include <gtest/gtest.h>

#include <charconv>
#include <string>

#include "kernel/canonical_hash.hpp"
#include "kernel/state_hash.hpp"
#include "sim_fixtures.hpp"
#include "support/golden.hpp"

namespace kernel {
namespace {

class FirstPoints final : public ObservationSink {
 public:
  explicit FirstPoints(const Model& model) : model_(model) {}
  void on_point(const DensePoint& p) override {
    if (rows_ >= 200) return;
    ++rows_;
    text_ += std::to_string(p.ordinal) + "," + std::to_string(p.time_ms) + "," + model_.drivables[p.drivable].id;
    for (const double value : {p.route_m, p.position_m, p.speed_mps, p.next_speed_mps, p.gap_m}) {
      char number[32];
      text_ += ',';
      text_.append(number, std::to_chars(number, number + sizeof number, value).ptr);
    }
    text_ += p.sighted ? ",1\n" : ",0\n";
  }
  void on_exit(std::uint32_t, std::int64_t, std::int64_t) override {}
  std::string text_;

 private:
  const Model& model_;
  int rows_ = 0;
};

std::string golden_text(const char* command, const Model& model, int steps) {
  Simulator simulator(model);
  State state(model);
  FirstPoints points(model);
  std::string hashes;
  for (int k = 1; k <= steps; ++k) {
    simulator.step(state, &points);
    if (k % 10 == 0) {
      char hex[17];
      format_hash_hex(digest_state(state).total, hex);
      hashes += "step " + std::to_string(k) + " " + hex + "\n";
    }
  }
  return std::string("# ") + command + "\n# state hash every 10 steps\n" + hashes +
         "# first 200 dense points: ordinal,t_ms,drivable,route_m,position_m,speed_mps,next_speed_mps,gap_m,sighted\n" +
         points.text_;
}

TEST(GoldenRuns, RingWithIdm) {
  ModelOptions options;
  options.seed = 1;
  options.cameras = parse_camera_options("points:0,57.5,115,172.5").value();
  const Model model = imin_test::model_of("ring", DriverKind::idm, 120, options);
  imin_test::expect_matches_golden(
      "kernel/ring_idm.txt",
      golden_text("imin simulate --scenario ring --driver idm --seed 1 --duration 120", model, 120));
}

TEST(GoldenRuns, IntersectionWithCityflow) {
  ModelOptions options;
  options.seed = 1;
  options.cameras.kind = CameraOptions::Kind::signals;
  const Model model = imin_test::model_of("intersection", DriverKind::cityflow, 120, options);
  imin_test::expect_matches_golden(
      "kernel/intersection_cityflow.txt",
      golden_text("imin simulate --scenario intersection --driver cityflow --seed 1 --duration 120", model, 120));
}

}  // namespace
}  // namespace kernel
