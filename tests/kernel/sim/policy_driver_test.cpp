// The policy driver: a network drives every vehicle of the ring; the run is deterministic (same seed, same hash)
// and allocation-free, with float32 and fixed-point models, evaluating the Beta mean or sampling it.
#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "kernel/state_hash.hpp"
#include "learner/float_mlp.hpp"
#include "learner/quantizer.hpp"
#include "nn/model_file.hpp"
#include "sim_fixtures.hpp"
#include "support/allocation_counter.hpp"

namespace kernel {
namespace {

std::vector<std::uint8_t> policy_file(bool fixed_point) {
  learner::FloatMlp policy = learner::initial_mlp({11, 32, 32, 2}, nn::Activation::tanh, 9, 1);
  policy.biases[2] = {1.0f, 0.5f};  // a mean above one half: the vehicles drive
  if (!fixed_point) {
    std::vector<std::uint8_t> bytes(nn::model_file_bytes(policy.mlp()));
    nn::write_model(policy.mlp(), 20.0f, bytes.data(), bytes.size());
    return bytes;
  }
  const learner::QuantizedMlp q = learner::quantize(policy.mlp()).value();
  std::vector<std::uint8_t> bytes(nn::model_file_bytes(q.mlp()));
  nn::write_model(q.mlp(), 20.0f, bytes.data(), bytes.size());
  return bytes;
}

std::vector<std::uint64_t> run_policy(bool fixed_point, bool samples, std::uint64_t seed, int steps, bool guard) {
  ModelOptions options;
  options.policy_file = policy_file(fixed_point);
  options.policy_samples = samples;
  options.seed = seed;
  const Model model = imin_test::model_of("ring", DriverKind::policy, steps, options);
  Simulator simulator(model);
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

TEST(PolicyDriver, TheBuilderRefusesAModelOfTheWrongShapeOrADamagedFile) {
  learner::FloatMlp wrong = learner::initial_mlp({5, 8, 2}, nn::Activation::tanh, 1, 1);
  ModelOptions options;
  options.driver = DriverKind::policy;
  options.policy_file.resize(nn::model_file_bytes(wrong.mlp()));
  nn::write_model(wrong.mlp(), 20.0f, options.policy_file.data(), options.policy_file.size());
  const Expected<Model> shape = build_model(spec::load_scenario("ring").value(), options);
  ASSERT_FALSE(shape.ok());
  EXPECT_EQ(shape.error().message,
            "policy model: 5 inputs and 2 outputs; expected 11 observation features in and the 2 Beta-head outputs out");
  options.policy_file[20] ^= 1;
  const Expected<Model> damaged = build_model(spec::load_scenario("ring").value(), options);
  ASSERT_FALSE(damaged.ok());
  EXPECT_EQ(damaged.error().message.rfind("policy model: ", 0), 0u);
}

}  // namespace
}  // namespace kernel
