// The policy driver and the kernel's training API: a network supplied per run (Simulator::set_policy) drives every
// vehicle of the ring; the run is deterministic (same seed, same hash) and allocation-free, with float32 and
// fixed-point models, evaluating the Beta mean or sampling it; new weights cost no allocation; every point
// reports the features the policy saw, its action and Beta parameters, and how the trajectory ends, and each is the
// vehicle's own decision (its row through the network alone, its draw from its own stream); with the
// model's policy stop lines, a policy that always asks for top speed never enters a link on red (without them, it
// does).
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <optional>
#include <vector>

#include "kernel/observation_features.hpp"
#include "kernel/random/samplers.hpp"
#include "kernel/random/vehicle_stream.hpp"
#include "kernel/state_hash.hpp"
#include "learner/export/quantization_check.hpp"
#include "learner/nets/float_mlp.hpp"
#include "nn/beta_head.hpp"
#include "nn/model_file.hpp"
#include "sim_fixtures.hpp"
#include "support/allocation_counter.hpp"

namespace kernel {
namespace {

learner::FloatMlp float_policy(std::uint64_t seed = 9) {
  learner::FloatMlp policy = learner::initial_mlp({11, 32, 32, 2}, nn::Activation::tanh, seed, 1);
  policy.biases[2] = {1.0f, 0.5f};  // a mean above one half: the vehicles drive
  return policy;
}

// A policy as the command line gets it: an .imn file read by nn/ into storage.
struct PolicyFile {
  std::vector<std::uint8_t> bytes;
  std::vector<std::uint32_t> storage;
  nn::Model model;
};

PolicyFile policy_file(bool fixed_point) {
  PolicyFile file;
  const learner::FloatMlp policy = float_policy();
  if (!fixed_point) {
    file.bytes.resize(nn::model_file_bytes(policy.mlp()));
    nn::write_model(policy.mlp(), 20.0f, file.bytes.data(), file.bytes.size());
  } else {
    const learner::QuantizedMlp q = learner::quantize_over_its_box(policy.mlp()).value();
    file.bytes.resize(nn::model_file_bytes(q.mlp()));
    nn::write_model(q.mlp(), 20.0f, file.bytes.data(), file.bytes.size());
  }
  file.storage.resize(file.bytes.size() / 4 + 1);
  nn::ModelError error;
  EXPECT_TRUE(nn::read_model(file.bytes.data(), file.bytes.size(), file.storage.data(), file.storage.size() * 4,
                             &file.model, &error))
      << error.message;
  return file;
}

std::vector<std::uint64_t> run_policy(bool fixed_point, bool samples, std::uint64_t seed, int steps, bool guard) {
  const PolicyFile file = policy_file(fixed_point);
  const Model model = imin_test::model_of("ring", DriverKind::policy, steps);
  Simulator simulator(model);
  EXPECT_TRUE(simulator.set_policy({file.model, samples, seed}).ok());
  State state(model);
  std::vector<std::uint64_t> hashes;
  hashes.reserve(static_cast<std::size_t>(steps));
  {
    std::optional<imin_test::AllocationGuard> no_allocation;
    if (guard) no_allocation.emplace("policy stepping");
    for (int k = 0; k < steps; ++k) {
      simulator.step(state, nullptr);
      hashes.push_back(digest_state(state).total);
    }
  }
  EXPECT_GT(state.route_m()[0], 100.0) << "the policy must move the vehicles";
  EXPECT_EQ(imin_test::smallest_gap_m(model, state) >= -1e-6, true);
  return hashes;
}

TEST(PolicyDriver, AFloatPolicyDrivesTheRingDeterministicallyWithoutAllocating) {
  const std::vector<std::uint64_t> first = run_policy(false, false, 1, 3000, true);
  EXPECT_EQ(first, run_policy(false, false, 1, 3000, false));
}

TEST(PolicyDriver, AFixedPointPolicyDrivesTheRingDeterministicallyWithoutAllocating) {
  const std::vector<std::uint64_t> first = run_policy(true, false, 1, 3000, true);
  EXPECT_EQ(first, run_policy(true, false, 1, 3000, false));
}

TEST(PolicyDriver, SamplingIsSeededAndDeterministic) {
  const std::vector<std::uint64_t> first = run_policy(false, true, 4, 600, true);
  EXPECT_EQ(first, run_policy(false, true, 4, 600, false));
  EXPECT_NE(first.back(), run_policy(false, true, 5, 600, false).back()) << "the seed must matter";
  EXPECT_NE(first.back(), run_policy(false, false, 4, 600, false).back()) << "sampling differs from the mean";
}

TEST(PolicyDriver, SetPolicyRefusesANetworkOfTheWrongShape) {
  const learner::FloatMlp wrong = learner::initial_mlp({5, 8, 2}, nn::Activation::tanh, 1, 1);
  const Model model = imin_test::model_of("ring", DriverKind::policy, 10);
  Simulator simulator(model);
  const Expected<void> refused = simulator.set_policy({learner::float_model(wrong, 20.0f), false, 0});
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(
      refused.error().message,
      "policy model: 5 inputs and 2 outputs; expected 11 observation features in and the 2 Beta-head outputs out");
}

TEST(PolicyDriverDeathTest, SteppingWithoutAPolicyStopsWithAMessage) {
  const Model model = imin_test::model_of("ring", DriverKind::policy, 10);
  Simulator simulator(model);
  State state(model);
  EXPECT_DEATH(simulator.step(state, nullptr), "the policy driver needs set_policy before step");
}

TEST(PolicyDriver, NewWeightsTakeEffectAtTheNextStepWithoutAllocatingOrRebuilding) {
  learner::FloatMlp policy = float_policy();
  const Model model = imin_test::model_of("ring", DriverKind::policy, 200);
  Simulator simulator(model);
  ASSERT_TRUE(simulator.set_policy({learner::float_model(policy, 20.0f), true, 3}).ok());
  State state(model);
  for (int k = 0; k < 50; ++k) simulator.step(state, nullptr);
  State copy = state;
  std::uint64_t changed = 0, unchanged = 0;
  {
    imin_test::AllocationGuard no_allocation("new weights");
    policy.biases[2][0] = -1.0f;  // a slower policy, in the same memory
    ASSERT_TRUE(simulator.set_policy({learner::float_model(policy, 20.0f), true, 3}).ok());
    simulator.step(state, nullptr);
    changed = digest_state(state).total;
  }
  policy.biases[2][0] = 1.0f;
  ASSERT_TRUE(simulator.set_policy({learner::float_model(policy, 20.0f), true, 3}).ok());
  simulator.step(copy, nullptr);
  unchanged = digest_state(copy).total;
  EXPECT_NE(changed, unchanged) << "the new weights must drive the next step";
}

// Collects every point and exit of a run.
struct Recorder final : ObservationSink {
  struct Recorded {
    DensePoint point;
    std::vector<float> features;
  };
  std::vector<Recorded> points;
  std::map<std::uint32_t, std::int64_t> exits;  // ordinal -> exit time
  void on_point(const DensePoint& point) override {
    Recorded r{point, {}};
    if (point.features != nullptr) r.features.assign(point.features, point.features + kFeatureCount);
    r.point.features = nullptr;
    points.push_back(std::move(r));
  }
  void on_exit(std::uint32_t ordinal, std::int64_t, std::int64_t exit_ms) override { exits[ordinal] = exit_ms; }
};

TEST(PolicyDriver, EveryPointReportsTheFeaturesSeenTheActionDrawnAndTheBetaHead) {
  const learner::FloatMlp policy = float_policy();
  const nn::Model network = learner::float_model(policy, 20.0f);
  for (const bool samples : {false, true}) {
    const Model model = imin_test::model_of("ring", DriverKind::policy, 120);
    Simulator simulator(model);
    ASSERT_TRUE(simulator.set_policy({network, samples, 7}).ok());
    State state(model);
    Recorder recorder;
    for (int k = 0; k < 120; ++k) simulator.step(state, &recorder);
    ASSERT_EQ(recorder.points.size(), 120u * 22u);
    std::size_t driven_as_chosen = 0;
    for (const Recorder::Recorded& r : recorder.points) {
      float expected[kFeatureCount];
      observation_features(model, r.point, expected);
      ASSERT_EQ(r.features, std::vector<float>(expected, expected + kFeatureCount));
      float output[2];
      std::vector<float> scratch(nn::scratch_elements(network.mlp_f32(), 1));
      nn::forward(network.mlp_f32(), expected, 1, output, scratch.data());
      const nn::BetaParams head = nn::beta_head(output[0], output[1]);
      ASSERT_EQ(r.point.alpha, static_cast<double>(head.alpha));
      ASSERT_EQ(r.point.beta, static_cast<double>(head.beta));
      ASSERT_GT(r.point.action, 0.0);
      ASSERT_LT(r.point.action, 1.0);
      if (!samples) {
        ASSERT_EQ(r.point.action, static_cast<double>(head.mean));
      } else {
        // The step's batched decision is the vehicle's own: its draw from its stream (seed, vehicle, tick).
        random::RandomStream stream = random::vehicle_stream(7, random::VehiclePurpose::policy_sample, r.point.ordinal,
                                                             r.point.time_ms / model.interval_ms);
        ASSERT_EQ(r.point.action, random::beta_variate(stream, head.alpha, head.beta));
      }
      // The action is before the speed scale and the guard: the guard can only slow a vehicle down.
      const double chosen = r.point.action * 20.0;
      ASSERT_LE(r.point.next_speed_mps, chosen + 1e-9);
      driven_as_chosen += r.point.next_speed_mps == chosen ? 1 : 0;
    }
    EXPECT_GT(driven_as_chosen, recorder.points.size() / 2) << "most points drive at the chosen speed";
  }
}

TEST(PolicyDriver, OtherDriversReportNoDecision) {
  const Model model = imin_test::model_of("ring", DriverKind::idm, 5);
  Simulator simulator(model);
  State state(model);
  Recorder recorder;
  for (int k = 0; k < 5; ++k) simulator.step(state, &recorder);
  for (const Recorder::Recorded& r : recorder.points) {
    EXPECT_TRUE(r.features.empty());
    EXPECT_TRUE(std::isnan(r.point.action));
  }
}

// Every vehicle's trajectory ends exactly once: at its exit, or at the run's last step.
void expect_one_end_per_trajectory(const Model& model, const Recorder& recorder, std::int64_t steps) {
  std::map<std::uint32_t, std::vector<const DensePoint*>> by_vehicle;
  for (const Recorder::Recorded& r : recorder.points) by_vehicle[r.point.ordinal].push_back(&r.point);
  const std::int64_t last_ms = (steps - 1) * model.interval_ms;
  std::size_t exits = 0, cuts = 0;
  for (const auto& [ordinal, trajectory] : by_vehicle) {
    for (std::size_t k = 0; k + 1 < trajectory.size(); ++k) ASSERT_EQ(trajectory[k]->end, TrajectoryEnd::none);
    const DensePoint& last = *trajectory.back();
    if (recorder.exits.count(ordinal) != 0) {
      ASSERT_EQ(last.end, TrajectoryEnd::exit) << "vehicle " << ordinal;
      ASSERT_EQ(last.time_ms, recorder.exits.at(ordinal));  // CityFlow stamps an exit with the step's start
      ++exits;
    } else {
      ASSERT_EQ(last.end, TrajectoryEnd::time_limit) << "vehicle " << ordinal;
      ASSERT_EQ(last.time_ms, last_ms);
      ++cuts;
    }
  }
  EXPECT_GT(cuts, 0u);
  EXPECT_EQ(exits, recorder.exits.size());
}

TEST(TrajectoryEnds, AnExitEndsATrajectoryAndTheRunsLastStepCutsTheRest) {
  const std::int64_t steps = 400;
  const Model intersection = imin_test::model_of("intersection", DriverKind::cityflow, steps);
  Simulator simulator(intersection);
  State state(intersection);
  Recorder recorder;
  for (std::int64_t k = 0; k < steps; ++k) simulator.step(state, &recorder);
  ASSERT_GT(recorder.exits.size(), 10u);
  expect_one_end_per_trajectory(intersection, recorder, steps);
  // Steps past the model's duration cut nothing more.
  Recorder after;
  simulator.step(state, &after);
  for (const Recorder::Recorded& r : after.points) EXPECT_NE(r.point.end, TrajectoryEnd::time_limit);
}

TEST(TrajectoryEnds, OnTheRingEveryTrajectoryIsCutByTheTimeLimit) {
  const learner::FloatMlp policy = float_policy();
  const Model model = imin_test::model_of("ring", DriverKind::policy, 60);
  Simulator simulator(model);
  ASSERT_TRUE(simulator.set_policy({learner::float_model(policy, 20.0f), true, 1}).ok());
  State state(model);
  Recorder recorder;
  for (int k = 0; k < 60; ++k) simulator.step(state, &recorder);
  EXPECT_TRUE(recorder.exits.empty());
  expect_one_end_per_trajectory(model, recorder, 60);
}

// Vehicles that enter a lane link whose light has been red for the last 6 s (longer than a stop from 20 m/s at
// 4.5 m/s^2 takes, so that the light did not change inside a vehicle's stopping distance), over 300 s of the
// intersection: driven by a policy that always asks for top speed, or by another driver.
std::size_t red_link_entries(bool stop_lines, DriverKind driver = DriverKind::policy) {
  learner::FloatMlp fast = learner::initial_mlp({11, 8, 2}, nn::Activation::tanh, 3, 1);
  for (std::vector<float>& w : fast.weights) std::fill(w.begin(), w.end(), 0.0f);
  fast.biases.back() = {4.0f, -2.0f};  // Beta mean near 1: 20 m/s whatever the state
  ModelOptions options;
  options.policy_stop_lines = stop_lines;
  const Model model = imin_test::model_of("intersection", driver, 300, options);
  Simulator simulator(model);
  if (driver == DriverKind::policy) {
    EXPECT_TRUE(simulator.set_policy({learner::float_model(fast, 20.0f), false, 0}).ok());
  }
  State state(model);
  std::vector<std::vector<std::uint32_t>> phases;  // the signals' phases at the start of each step so far
  const auto red = [&model](const std::vector<std::uint32_t>& phase, const Drivable& link) {
    const Signal& signal = model.signals[link.signal];
    return model.phase_green[signal.first_green + phase[link.signal] * signal.road_link_count + link.road_link] == 0;
  };
  std::map<std::uint32_t, std::uint32_t> drivable_of;  // by spawn ordinal, before the step
  std::size_t entries = 0;
  for (int k = 0; k < 300; ++k) {
    phases.emplace_back(state.phase().begin(), state.phase().end());
    drivable_of.clear();
    for (std::uint32_t i = 0; i < state.counters().running; ++i) drivable_of[state.ordinal()[i]] = state.drivable()[i];
    simulator.step(state, nullptr);
    for (std::uint32_t i = 0; i < state.counters().running; ++i) {
      const auto before = drivable_of.find(state.ordinal()[i]);
      const std::uint32_t d = state.drivable()[i];
      if (before == drivable_of.end() || before->second == d || !model.is_link(d) || model.is_link(before->second))
        continue;
      const Drivable& link = model.drivables[d];
      if (link.signal == kNone || phases.size() < 6) continue;
      bool long_red = true;
      for (std::size_t back = phases.size() - 6; back < phases.size(); ++back)
        long_red = long_red && red(phases[back], link);
      entries += long_red ? 1 : 0;
    }
  }
  EXPECT_GT(state.counters().finished, 10u) << "the vehicles must drive";
  return entries;
}

TEST(PolicyDriver, WithThePolicyStopLinesATopSpeedPolicyNeverEntersALinkLongOnRed) {
  const std::size_t with = red_link_entries(true), without = red_link_entries(false);
  std::printf("links entered 6 s or more into red: %zu with the policy stop lines, %zu without; cityflow %zu\n", with,
              without, red_link_entries(false, DriverKind::cityflow));
  EXPECT_EQ(with, 0u);
  EXPECT_EQ(red_link_entries(false, DriverKind::cityflow), 0u) << "as CityFlow's own model";
  EXPECT_GT(without, 10u) << "without them the policy drives through red lights";
}

// The paper's released test cap (issue 28): a policy under Model::cityflow_cap, over 300 s of the intersection
// and of the 2019 rules' Hangzhou 4x4, digested after every step; and the same run driven by the cityflow driver.
std::vector<std::uint64_t> capped_run(const char* scenario, float bias, bool cap, DriverKind driver, int seconds) {
  learner::FloatMlp constant = learner::initial_mlp({11, 8, 2}, nn::Activation::tanh, 3, 1);
  for (std::vector<float>& w : constant.weights) std::fill(w.begin(), w.end(), 0.0f);
  constant.biases.back() = {bias, -bias};  // bias 4: a Beta mean near 1 (top speed); -4: near 0
  ModelOptions options;
  options.cityflow_cap = cap;
  if (std::string(scenario) == "hangzhou_4x4") options.cityflow_version = CityflowVersion::v2019;
  const Model model = imin_test::model_of(scenario, driver, seconds, options);
  Simulator simulator(model);
  if (driver == DriverKind::policy) {
    EXPECT_TRUE(simulator.set_policy({learner::float_model(constant, 20.0f), false, 0}).ok());
  }
  State state(model);
  std::vector<std::uint64_t> digests;
  for (int k = 0; k < seconds; ++k) {
    simulator.step(state, nullptr);
    digests.push_back(digest_state(state).total);
  }
  if (bias >= 0.0f) {
    EXPECT_GT(state.counters().finished, 10u) << scenario << ": the vehicles must drive";
  }
  return digests;
}

TEST(PolicyDriver, UnderTheCityflowCapATopSpeedPolicyDrivesExactlyAsTheCityflowDriver) {
  for (const char* scenario : {"intersection", "hangzhou_4x4"}) {
    const int seconds = 300;
    const std::vector<std::uint64_t> cityflow = capped_run(scenario, 0.0f, false, DriverKind::cityflow, seconds);
    EXPECT_EQ(capped_run(scenario, 4.0f, true, DriverKind::policy, seconds), cityflow)
        << scenario << ": min(top speed, cityflow's speed) is cityflow's speed at every step";
    EXPECT_NE(capped_run(scenario, 4.0f, false, DriverKind::policy, seconds), cityflow) << scenario;
    // A slow policy (about 1 m/s) is slower than CityFlow's model nearly everywhere: capped, it is not CityFlow.
    EXPECT_NE(capped_run(scenario, -4.0f, true, DriverKind::policy, seconds), cityflow) << scenario;
  }
}

// The cap binds every driver (the paper caps BC and CFM as well): from the same state, no vehicle of a capped
// Krauss or top-speed policy run ends a step faster than the cityflow driver would have it from there.
TEST(PolicyDriver, UnderTheCityflowCapNoDriverEndsAStepFasterThanTheCityflowDriverFromTheSameState) {
  learner::FloatMlp top = learner::initial_mlp({11, 8, 2}, nn::Activation::tanh, 3, 1);
  for (std::vector<float>& w : top.weights) std::fill(w.begin(), w.end(), 0.0f);
  top.biases.back() = {4.0f, -4.0f};
  for (const DriverKind driver : {DriverKind::krauss, DriverKind::policy}) {
    ModelOptions options;
    options.cityflow_cap = true;
    const Model model = imin_test::model_of("intersection", driver, 200, options);
    const Model cityflow = imin_test::model_of("intersection", DriverKind::cityflow, 200);
    Simulator simulator(model);
    if (driver == DriverKind::policy) {
      ASSERT_TRUE(simulator.set_policy({learner::float_model(top, 20.0f), false, 0}).ok());
    }
    State state(model);
    std::size_t compared = 0, faster = 0;
    for (int k = 0; k < 200; ++k) {
      State probe = state;
      Simulator(cityflow).step(probe, nullptr);
      simulator.step(state, nullptr);
      std::map<std::uint32_t, double> bound;
      for (std::uint32_t i = 0; i < probe.counters().running; ++i) bound[probe.ordinal()[i]] = probe.speed_mps()[i];
      for (std::uint32_t i = 0; i < state.counters().running; ++i) {
        const auto b = bound.find(state.ordinal()[i]);
        if (b == bound.end()) continue;
        ++compared;
        faster += state.speed_mps()[i] > b->second ? 1 : 0;
      }
    }
    EXPECT_GT(compared, 1000u);
    EXPECT_EQ(faster, 0u) << (driver == DriverKind::krauss ? "krauss" : "policy") << " ran faster than the cap";
  }
}

// The paper's released training (issue 28): under teacher forcing any policy's rollout is the cityflow driver's
// run step by step, and the points still carry the policy's own actions.
TEST(PolicyDriver, TeacherForcedAnyPolicyExecutesTheCityflowDriversSpeedAndRecordsItsOwnAction) {
  const learner::FloatMlp policy = float_policy();
  for (const bool forced : {true, false}) {
    ModelOptions options;
    options.policy_teacher_forced = forced;
    const Model model = imin_test::model_of("intersection", DriverKind::policy, 120, options);
    const Model expert = imin_test::model_of("intersection", DriverKind::cityflow, 120);
    Simulator simulator(model), reference(expert);
    ASSERT_TRUE(simulator.set_policy({learner::float_model(policy, 20.0f), true, 7}).ok());
    State state(model), expert_state(expert);
    Recorder recorder;
    bool same = true;
    for (int k = 0; k < 120; ++k) {
      simulator.step(state, &recorder);
      reference.step(expert_state, nullptr);
      same = same && digest_state(state).total == digest_state(expert_state).total;
    }
    EXPECT_EQ(same, forced) << (forced ? "teacher forced: the expert's run" : "free: the policy's own run");
    ASSERT_FALSE(recorder.points.empty());
    std::size_t differing = 0;  // recorded actions that are not the executed speed over the network's scale
    for (const Recorder::Recorded& r : recorder.points) {
      const DensePoint& p = r.point;
      EXPECT_TRUE(std::isfinite(p.action) && p.action > 0.0 && p.action < 1.0) << "a Beta sample in (0, 1)";
      differing += std::abs(p.action * 20.0 - p.next_speed_mps) > 1e-6 ? 1 : 0;
    }
    if (forced) {
      EXPECT_GT(differing, recorder.points.size() / 2) << "the policy's own samples, not CityFlow's speed";
    }
  }
}

}  // namespace
}  // namespace kernel
