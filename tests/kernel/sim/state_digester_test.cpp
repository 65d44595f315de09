// StateDigester: the digest of every step of a run equals digest_state's, field by field, although it re-hashes
// only the spawns the step changed; states that do not follow the last one digested are hashed whole.
#include <gtest/gtest.h>

#include "kernel/state_hash.hpp"
#include "sim_fixtures.hpp"

namespace kernel {
namespace {

// Steps `model` for its duration, digesting every state with a StateDigester and with digest_state.
void expect_every_step_digested_alike(const Model& model) {
  Simulator simulator(model);
  State state(model);
  StateDigester digester(model.spawns.size());
  const std::int64_t steps = model.duration_ms / model.interval_ms;
  std::uint32_t most_spawned = 0;
  for (std::int64_t k = 0; k < steps; ++k) {
    simulator.step(state, nullptr);
    const StateDigest fast = digester.digest(state);
    const StateDigest whole = digest_state(state);
    for (std::size_t f = 0; f < kStateFieldCount; ++f) {
      ASSERT_EQ(fast.fields[f], whole.fields[f])
          << "step " << k + 1 << ", field " << state_field_name(static_cast<StateField>(f));
    }
    ASSERT_EQ(fast.total, whole.total) << "step " << k + 1;
    most_spawned = state.counters().next_spawn;
  }
  EXPECT_GT(most_spawned, 256u) << "the run must spawn more than a few of the digester's 64-spawn chunks";
  EXPECT_GT(state.counters().finished, 64u) << "and finish vehicles, whose lifetimes then stay fixed";
}

TEST(StateDigester, DigestsEveryStepOfHangzhouAsDigestStateDoes) {
  ModelOptions options;
  options.use_signal_plan = false;
  expect_every_step_digested_alike(imin_test::model_of("hangzhou_4x4", DriverKind::cityflow, 900, options));
}

TEST(StateDigester, DigestsEveryStepOfThe2019BuildWithItsFirstLeaders) {
  ModelOptions options;
  options.cityflow_version = CityflowVersion::v2019;
  expect_every_step_digested_alike(imin_test::model_of("la_1x4", DriverKind::cityflow, 900, options));
}

TEST(StateDigester, HashesWholeAStateThatDoesNotFollowTheLastOne) {
  const Model model = imin_test::model_of("hangzhou_4x4", DriverKind::cityflow, 600);
  Simulator simulator(model);
  State state(model);
  std::vector<State> kept;
  for (int k = 0; k < 600; ++k) {
    simulator.step(state, nullptr);
    if (k % 100 == 99) kept.push_back(state);
  }
  StateDigester digester(model.spawns.size());
  // Forwards with gaps, backwards, and the same state twice.
  for (const std::size_t j : {1u, 3u, 4u, 2u, 0u, 0u, 5u, 1u}) {
    EXPECT_EQ(digester.digest(kept[j]).total, digest_state(kept[j]).total) << "kept state " << j;
  }
}

TEST(StateDigester, HashesWholeAnotherStateOneStepOn) {
  // Hangzhou with its signal plan and with the roadnet's fixed phase times: states one tick apart share a tick
  // count and the spawn schedule, not which vehicles have entered and left.
  const Model model = imin_test::model_of("hangzhou_4x4", DriverKind::cityflow, 900);
  ModelOptions fixed_phases;
  fixed_phases.use_signal_plan = false;
  const Model other = imin_test::model_of("hangzhou_4x4", DriverKind::cityflow, 900, fixed_phases);
  Simulator simulator(model), other_simulator(other);
  State state(model), other_state(other);
  StateDigester digester(std::max(model.spawns.size(), other.spawns.size()));
  for (int k = 0; k < 600; ++k) {
    simulator.step(state, nullptr);
    other_simulator.step(other_state, nullptr);
    if (k == 598) digester.digest(state);
  }
  // other_state is one tick after the state last digested, but another object: hashed whole.
  ASSERT_NE(digest_state(state).fields[static_cast<std::size_t>(StateField::lifetimes)],
            digest_state(other_state).fields[static_cast<std::size_t>(StateField::lifetimes)]);
  EXPECT_EQ(digester.digest(other_state).total, digest_state(other_state).total);
}

}  // namespace
}  // namespace kernel
