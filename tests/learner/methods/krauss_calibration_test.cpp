// Krauss calibration: the sighting loss is 0 for the expert's own run and grows with a parameter's distance; random
// and tabu search on a small budget beat the scenario's default parameters on the sparse objective against an
// expert with hidden Krauss parameters, and are deterministic; the calibration method resumed from a checkpoint of
// its first evaluations replays their losses (without simulating them again) and then equals the uninterrupted
// search; evaluations of another search are refused.
#include "learner/methods/krauss_calibration.hpp"

#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <set>

#include "kernel/sim/sim_fixtures.hpp"
#include "learner/eval/evaluation.hpp"

namespace {

constexpr int kSeconds = 240;

const kernel::Model& krauss_model() {
  static const kernel::Model model = [] {
    kernel::ModelOptions options;
    options.krauss_sigma = 0.0;  // deterministic, so the expert is reachable exactly
    options.cameras = kernel::parse_camera_options("signals").value();  // a zone 30-75 m before every stop line
    return imin_test::model_of("intersection", kernel::DriverKind::krauss, kSeconds, options);
  }();
  return model;
}

const learner::KraussParameters kHidden = {7.0, 1.0, 2.0};  // slow and gentle, below every lane limit

// The hidden expert's camera sightings as tracks.
struct SightingSink final : kernel::ObservationSink {
  std::map<std::uint32_t, learner::VehicleTrack> tracks;
  void on_point(const kernel::DensePoint& p) override {
    if (!p.sighted) return;
    learner::VehicleTrack& t = tracks[p.ordinal];
    t.vehicle = p.ordinal;
    t.samples.push_back({p.time_ms, p.route_m, p.speed_mps});
  }
  void on_exit(std::uint32_t, std::int64_t, std::int64_t) override {}
};

const std::vector<learner::VehicleTrack>& sightings() {
  static const std::vector<learner::VehicleTrack> all = [] {
    const kernel::Model expert = learner::with_krauss_parameters(krauss_model(), kHidden);
    kernel::Simulator simulator(expert);
    kernel::State state(expert);
    SightingSink sink;
    for (int k = 0; k < kSeconds; ++k) simulator.step(state, &sink);
    std::vector<learner::VehicleTrack> out;
    for (auto& [ordinal, track] : sink.tracks) out.push_back(track);
    return out;
  }();
  return all;
}

double loss_with(const learner::KraussParameters& p) {
  std::int64_t end = 0;
  const std::vector<learner::VehicleTrack> simulated =
      learner::driver_tracks(learner::with_krauss_parameters(krauss_model(), p), &end);
  return learner::sighting_loss(sightings(), simulated, end);
}

double default_loss() {
  std::int64_t end = 0;
  return learner::sighting_loss(sightings(), learner::driver_tracks(krauss_model(), &end), end);
}

TEST(Calibration, TheLossIsZeroAtTheHiddenParametersAndGrowsAwayFromThem) {
  ASSERT_GT(sightings().size(), 20u);
  EXPECT_EQ(loss_with(kHidden), 0.0);
  const double near = loss_with({kHidden.max_speed_mps * 1.1, kHidden.max_accel_mps2, kHidden.max_decel_mps2});
  const double far = loss_with({kHidden.max_speed_mps * 1.5, kHidden.max_accel_mps2, kHidden.max_decel_mps2});
  EXPECT_GT(near, 0.0);
  EXPECT_GT(far, near);
}

TEST(Calibration, RandomAndTabuSearchBeatTheDefaultParametersDeterministically) {
  const double baseline = default_loss();
  const kernel::random::RandomStream random(1, 7);
  const auto rs_search = learner::random_search(20, random);
  const learner::CalibrationResult rs = learner::run_search(krauss_model(), sightings(), *rs_search);
  EXPECT_EQ(rs.evaluated.size(), 20u);
  EXPECT_LT(rs.best.loss, baseline);
  const auto again = learner::random_search(20, random);
  EXPECT_EQ(learner::run_search(krauss_model(), sightings(), *again).best.loss, rs.best.loss);
  const auto ts_search = learner::tabu_search(5);
  const learner::CalibrationResult ts = learner::run_search(krauss_model(), sightings(), *ts_search);
  EXPECT_LT(ts.best.loss, baseline);
  // The walk evaluates each grid point once: the space shrinks as the paper's code removes evaluated points.
  std::set<std::array<double, 3>> seen;
  for (const learner::CalibrationStep& step : ts.evaluated) {
    const std::array<double, 3> p = {step.parameters.max_speed_mps, step.parameters.max_accel_mps2,
                                     step.parameters.max_decel_mps2};
    EXPECT_TRUE(seen.insert(p).second) << "evaluated twice: " << p[0] << ", " << p[1] << ", " << p[2];
  }
  EXPECT_EQ(ts.evaluated.size(), 1u + 10u * 5u) << "the start, then 10 neighbours per move";
  std::printf(
      "default loss %.3f; random search %.3f at (%.2f m/s, %.2f, %.2f m/s2); tabu %.3f at (%.2f, %.2f, %.2f)"
      " after %zu evaluations; hidden (%.2f, %.2f, %.2f)\n",
      baseline, rs.best.loss, rs.best.parameters.max_speed_mps, rs.best.parameters.max_accel_mps2,
      rs.best.parameters.max_decel_mps2, ts.best.loss, ts.best.parameters.max_speed_mps,
      ts.best.parameters.max_accel_mps2, ts.best.parameters.max_decel_mps2, ts.evaluated.size(), kHidden.max_speed_mps,
      kHidden.max_accel_mps2, kHidden.max_decel_mps2);
}

bool same(const learner::CalibrationStep& a, const learner::CalibrationStep& b) {
  return a.loss == b.loss && a.parameters.max_speed_mps == b.parameters.max_speed_mps &&
         a.parameters.max_accel_mps2 == b.parameters.max_accel_mps2 &&
         a.parameters.max_decel_mps2 == b.parameters.max_decel_mps2;
}

// The calibration method of `tabu` or random search over `budget`, as the method-kind table builds it.
std::unique_ptr<learner::KraussCalibration> calibration(bool tabu, int budget) {
  const kernel::random::RandomStream random(4, 7);
  return std::make_unique<learner::KraussCalibration>(
      krauss_model(), sightings(), tabu ? "cfm-ts" : "cfm-rs",
      [=]() { return tabu ? learner::tabu_search(budget) : learner::random_search(budget, random); },
      tabu ? 1 + 10 * budget : budget);
}

TEST(Calibration, AResumedSearchReplaysItsKnownEvaluationsAndThenEqualsTheUninterruptedOne) {
  for (const bool tabu : {false, true}) {
    const std::unique_ptr<learner::KraussCalibration> whole = calibration(tabu, tabu ? 2 : 8);
    while (!whole->finished()) whole->iterate();
    const learner::CalibrationResult& all = whole->so_far();
    // Resumed after 5 evaluations: the same evaluations and best.
    const std::unique_ptr<learner::KraussCalibration> first = calibration(tabu, tabu ? 2 : 8);
    for (int k = 0; k < 5; ++k) first->iterate();
    const learner::Checkpoint saved = first->checkpoint();
    const std::unique_ptr<learner::KraussCalibration> again = calibration(tabu, tabu ? 2 : 8);
    ASSERT_TRUE(again->restore(saved).ok());
    EXPECT_EQ(again->iterations_done(), 5u);
    while (!again->finished()) again->iterate();
    ASSERT_EQ(again->so_far().evaluated.size(), all.evaluated.size());
    for (std::size_t k = 0; k < all.evaluated.size(); ++k)
      EXPECT_TRUE(same(again->so_far().evaluated[k], all.evaluated[k])) << k;
    EXPECT_TRUE(same(again->so_far().best, all.best));
    EXPECT_EQ(again->weight_hash(), whole->weight_hash());
    // A known loss is taken, not simulated again (a marked loss comes back as it was given).
    learner::Checkpoint marked = saved;
    std::vector<double> table = marked.table("evaluations", 4).value();
    table[4 + 3] = -1.0;
    marked.put_table("evaluations", 4, table);
    const std::unique_ptr<learner::KraussCalibration> replayed = calibration(tabu, tabu ? 2 : 8);
    ASSERT_TRUE(replayed->restore(marked).ok());
    EXPECT_EQ(replayed->so_far().evaluated[1].loss, -1.0);
    EXPECT_EQ(replayed->so_far().best.loss, -1.0);
    // Evaluations of another search are refused, and leave the method as it was.
    table[2 * 4] += 1e-9;
    marked.put_table("evaluations", 4, table);
    const std::uint64_t before = replayed->weight_hash();
    const kernel::Expected<void> other = replayed->restore(marked);
    ASSERT_FALSE(other.ok());
    EXPECT_EQ(other.error().message,
              "evaluation 3 of the checkpoint has other parameters than this search draws: it is from another search "
              "(method, seed or expert)");
    EXPECT_EQ(replayed->weight_hash(), before);
  }
}

}  // namespace
