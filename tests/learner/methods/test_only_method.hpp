// A method that exists only in the tests, to show that a method is one file plus one row: this file is the whole of
// it (the class, its factory and its row of the method-kind table). "steepest-bc" clones the expert's actions by one
// full-batch Adam step of the Beta likelihood per iteration, from weights of its seed; option "step" is Adam's
// learning rate. Nothing outside this file knows it: a test adds its row to a table of its own.
#pragma once

#include <memory>

#include "kernel/canonical_hash.hpp"
#include "learner/methods/behavioural_cloning.hpp"
#include "learner/methods/method_kind.hpp"

namespace imin_test {

class SteepestBc final : public learner::Method {
 public:
  explicit SteepestBc(const learner::MethodSetup& setup)
      : observations_(setup.expert.observations()),
        actions_(setup.expert.actions(setup.speed_scale_mps)),
        scale_(setup.speed_scale_mps),
        planned_(static_cast<std::uint64_t>(setup.iterations)),
        policy_(learner::initial_trainable_mlp({11, 8, 2}, nn::Activation::tanh, setup.seed, 0x7465'7374ull)),
        adam_(policy_.parameter_count(), {setup.settings.number("step")}) {}

  learner::IterationReport iterate() override {
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(policy_.parameter_count()));
    const double loss = learner::bc_loss(policy_, observations_, actions_, learner::BcLoss::beta_likelihood, &gradient);
    adam_.step(policy_.parameters(), gradient);
    return {++done_, {{"loss", loss, 5}}};
  }
  std::uint64_t iterations_done() const override { return done_; }
  std::uint64_t planned_iterations() const override { return planned_; }
  learner::Checkpoint checkpoint() const override {
    learner::Checkpoint c;
    c.iteration = done_;
    c.put_network("policy", policy_);
    c.put_adam("policy.adam", adam_);
    return c;
  }
  kernel::Expected<void> restore(const learner::Checkpoint& c) override {
    const kernel::Expected<void> restored =
        learner::PartRestore(c).network("policy", policy_).adam("policy.adam", adam_).apply();
    if (restored.ok()) done_ = c.iteration;
    return restored;
  }
  const learner::TrainableMlp* policy() const override { return &policy_; }
  learner::TrainedResult result() const override {
    learner::TrainedResult r;
    r.networks.push_back({"policy", policy_, scale_});
    return r;
  }
  std::uint64_t weight_hash() const override {
    kernel::CanonicalHasher hasher;
    for (Eigen::Index k = 0; k < policy_.parameters().size(); ++k) hasher.add_f64(policy_.parameters()[k]);
    hasher.add_u64(adam_.steps());
    return hasher.digest();
  }
  // For the runner's divergence test: poisons the policy's weights.
  void poison() { policy_.parameters().setConstant(std::numeric_limits<double>::quiet_NaN()); }

 private:
  Eigen::MatrixXd observations_;
  std::vector<double> actions_;
  double scale_;
  std::uint64_t planned_;
  learner::TrainableMlp policy_;
  learner::Adam adam_;
  std::uint64_t done_ = 0;
};

// The row.
inline learner::MethodKind steepest_bc_kind() {
  return {.name = "steepest-bc",
          .title = "Steepest BC",
          .summary = "one full-batch Adam step of behavioural cloning per iteration",
          .unit = "iteration",
          .trains = learner::Trains::policy,
          .default_iterations = 10,
          .budget = learner::ExperimentBudget::bc_epochs,
          .options = {{"step", "steepest-bc: Adam's learning rate", learner::MethodOption::Type::number, 1e-2, 1e-6,
                       1.0, "0.01"}},
          .make = [](const learner::MethodSetup& setup) -> kernel::Expected<std::unique_ptr<learner::Method>> {
            return std::unique_ptr<learner::Method>(std::make_unique<SteepestBc>(setup));
          }};
}

// The built-in table with the test-only row after its rows.
inline learner::MethodTable table_with_steepest_bc() {
  learner::MethodTable table = learner::builtin_methods();
  table.push_back(steepest_bc_kind());
  return table;
}

}  // namespace imin_test
