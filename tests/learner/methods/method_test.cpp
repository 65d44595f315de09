// Every method of the method-kind table through learner::Method alone (one typed test, a type per row, and the
// adversarial rows again with every remedy of issue 27 on): built by its row's factory from the same MethodSetup,
// the same seed gives the same checkpoint bytes and result, another seed other ones, a run restored after
// iteration 1 from the checkpoint's bytes equals the uninterrupted one, and two rollout threads give one thread's
// bytes.
#include <gtest/gtest.h>

#include "learner/methods/method_kind.hpp"
#include "learner/ring_expert.hpp"

namespace {

constexpr int kSeconds = 30;

const imin_test::RingExpert& expert() {
  static const imin_test::RingExpert e = imin_test::simulate_ring_expert(kSeconds);
  return e;
}

// The models a method trains on: the ring with the policy driver and its cameras, or with the krauss1998 driver.
const kernel::Model& model_for(const learner::MethodKind& kind) {
  static const kernel::Model policy =
      imin_test::model_of("ring", kernel::DriverKind::policy, kSeconds, imin_test::ring_cameras());
  static const kernel::Model krauss = imin_test::model_of("ring", kernel::DriverKind::krauss1998, kSeconds);
  return kind.trains == learner::Trains::krauss ? krauss : policy;
}

using Given = std::vector<std::pair<std::string, double>>;

// The row of each type of the typed test, and the options it is given beyond the small budgets.
struct CfmRs {
  static constexpr const char* kName = "cfm-rs";
  static Given given() { return {}; }
};
struct CfmTs {
  static constexpr const char* kName = "cfm-ts";
  static Given given() { return {}; }
};
struct Bc {
  static constexpr const char* kName = "bc";
  static Given given() { return {}; }
};
struct Gail {
  static constexpr const char* kName = "gail";
  static Given given() { return {}; }
};
struct ImInGail {
  static constexpr const char* kName = "imin-gail";
  static Given given() { return {}; }
};
// The remedies both adversarial rows share.
Given shared_remedies() {
  return {{"policy-steps", 2}, {"bootstrap-exits", 1},   {"observation-matched", 1}, {"sighted-rewards", 1},
          {"logit-reward", 1}, {"warm-start-epochs", 2}, {"warm-start-lr", 3e-4}};
}
struct GailEveryRemedy {
  static constexpr const char* kName = "gail";
  static Given given() {
    Given g = shared_remedies();
    g.insert(g.end(), {{"discriminator-steps", 5},
                       {"discriminator-batch", 16},
                       {"discriminator-replay", 3},
                       {"discriminator-freeze", 0.99},
                       {"discriminator-entropy", 1e-3},
                       {"gradient-penalty", 10.0}});
    return g;
  }
};
struct GailWassersteinCritic {
  static constexpr const char* kName = "gail";
  static Given given() { return {{"wasserstein-critic", 1}, {"gradient-penalty", 2.0}, {"discriminator-replay", 2}}; }
};
struct ImInGailEveryRemedy {
  static constexpr const char* kName = "imin-gail";
  static Given given() {
    Given g = shared_remedies();
    g.insert(g.end(), {{"indnet-steps", 5}, {"indnet-batch", 16}, {"symmetric-generated", 1}});
    return g;
  }
};

// The paper's released training (issue 28): the update schedule, gamma 0, the discriminator once then frozen; and the
// released ImIn-GAIL (its reconstruction discriminator over [x_s, x_e, dt] rows).
Given released_schedule() { return {{"update-window", 10}, {"gamma", 0.0}}; }
struct GailReleased {
  static constexpr const char* kName = "gail";
  static Given given() {
    Given g = released_schedule();
    g.insert(g.end(), {{"discriminator-rounds", 1}, {"discriminator-steps", 5}, {"discriminator-batch", 64}});
    return g;
  }
};
struct ImInGailReleased {
  static constexpr const char* kName = "imin-gail";
  static Given given() {
    Given g = released_schedule();
    g.insert(g.end(), {{"released-variant", 1}, {"indnet-rounds", 1}, {"indnet-steps", 5}, {"indnet-batch", 64}});
    return g;
  }
};

template <class Row>
class EveryMethod : public ::testing::Test {
 protected:
  const learner::MethodKind& kind() const { return *learner::find_method(Row::kName); }

  // The row's method for `seed`, with small budgets (one InDNet epoch, one discriminator epoch).
  std::unique_ptr<learner::Method> make(std::uint64_t seed, int iterations = 3, int threads = 1,
                                        int rollouts = 1) const {
    learner::MethodSetup setup;
    setup.model = &model_for(kind());
    setup.expert = expert().sparse;
    setup.seed = seed;
    setup.iterations = iterations;
    setup.threads = threads;
    Given given = Row::given();
    if (rollouts > 1 && learner::has_option(kind(), "rollouts")) given.emplace_back("rollouts", rollouts);
    if (learner::has_option(kind(), "indnet-epochs")) given.emplace_back("indnet-epochs", 1);
    if (learner::has_option(kind(), "discriminator-epochs")) given.emplace_back("discriminator-epochs", 1);
    setup.settings = learner::settings_for(kind(), given);
    kernel::Expected<std::unique_ptr<learner::Method>> made = kind().make(setup);
    EXPECT_TRUE(made.ok()) << made.error().message;
    return std::move(made).value();
  }

  // The bytes a method's state is: its checkpoint, tagged as the runner tags it.
  static std::vector<std::uint8_t> bytes_of(const learner::Method& method) {
    learner::Checkpoint c = method.checkpoint();
    c.method = Row::kName;
    return learner::encode_checkpoint(c);
  }

  static void run(learner::Method& method) {
    while (!method.finished()) method.iterate();
  }
};

using Rows = ::testing::Types<CfmRs, CfmTs, Bc, Gail, ImInGail, GailEveryRemedy, GailWassersteinCritic,
                              ImInGailEveryRemedy, GailReleased, ImInGailReleased>;
TYPED_TEST_SUITE(EveryMethod, Rows);

TYPED_TEST(EveryMethod, TheSameSeedGivesTheSameBytesAndAnotherSeedOthers) {
  const std::unique_ptr<learner::Method> a = this->make(1), b = this->make(1), c = this->make(2);
  for (learner::Method* m : {a.get(), b.get(), c.get()}) this->run(*m);
  EXPECT_EQ(a->iterations_done(), b->iterations_done());
  EXPECT_GE(a->iterations_done(), 1u);
  EXPECT_EQ(this->bytes_of(*a), this->bytes_of(*b));
  EXPECT_EQ(a->weight_hash(), b->weight_hash());
  EXPECT_NE(this->bytes_of(*a), this->bytes_of(*c));
  EXPECT_NE(a->weight_hash(), c->weight_hash());
  // The result is the state's: a policy (and an interpolator) or the calibrated parameters.
  const learner::TrainedResult r = a->result();
  EXPECT_EQ(r.krauss, this->kind().trains == learner::Trains::krauss);
  EXPECT_EQ(r.networks.empty(), r.krauss);
  EXPECT_EQ(a->policy() == nullptr, r.krauss);
  EXPECT_TRUE(a->finite());
}

TYPED_TEST(EveryMethod, ARunRestoredAfterIterationOneEqualsTheUninterruptedOne) {
  const std::unique_ptr<learner::Method> whole = this->make(5);
  this->run(*whole);
  const std::unique_ptr<learner::Method> first = this->make(5);
  const learner::IterationReport report = first->iterate();
  EXPECT_EQ(report.iteration, 1u);
  EXPECT_FALSE(report.figures.empty());
  const std::vector<std::uint8_t> saved = this->bytes_of(*first);
  const kernel::Expected<learner::Checkpoint> decoded = learner::decode_checkpoint(saved.data(), saved.size());
  ASSERT_TRUE(decoded.ok()) << decoded.error().message;
  const std::unique_ptr<learner::Method> resumed = this->make(5);
  ASSERT_TRUE(resumed->restore(decoded.value()).ok());
  EXPECT_EQ(resumed->iterations_done(), 1u);
  this->run(*resumed);
  EXPECT_EQ(resumed->iterations_done(), whole->iterations_done());
  EXPECT_EQ(this->bytes_of(*resumed), this->bytes_of(*whole));
  EXPECT_EQ(resumed->weight_hash(), whole->weight_hash());
}

TYPED_TEST(EveryMethod, TwoThreadsGiveOneThreadsBytes) {
  const std::unique_ptr<learner::Method> one = this->make(7, 2, 1, 2), two = this->make(7, 2, 2, 2);
  this->run(*one);
  this->run(*two);
  EXPECT_EQ(this->bytes_of(*one), this->bytes_of(*two));
}

}  // namespace
