#include "learner/methods/gail_trainer.hpp"

#include "kernel/canonical_hash.hpp"
#include "kernel/observation_features.hpp"
#include "learner/methods/method_kind.hpp"
#include "learner/streams.hpp"

namespace learner {
namespace {

std::vector<std::uint32_t> discriminator_widths(const GailOptions& options) {
  std::vector<std::uint32_t> w = {static_cast<std::uint32_t>(kernel::kFeatureCount + 1)};
  w.insert(w.end(), options.discriminator_hidden.begin(), options.discriminator_hidden.end());
  w.push_back(1);
  return w;
}

}  // namespace

GailTrainer::GailTrainer(const kernel::Model& model, GailOptions options, Eigen::MatrixXd expert_inputs)
    : options_(std::move(options)),
      expert_(std::move(expert_inputs)),
      discriminator_(initial_trainable_mlp(discriminator_widths(options_), nn::Activation::tanh, options_.trainer.seed,
                                           streams::kDiscriminatorInit)),
      discriminator_adam_(discriminator_.parameter_count(), options_.discriminator_adam),
      discriminator_stream_(options_.trainer.seed, streams::kDiscriminatorShuffle) {
  generator_ = std::make_unique<TrpoTrainer>(model, options_.trainer, [this](RolloutBatch& b) { reward(b); });
}

void GailTrainer::reward(RolloutBatch& batch) {
  const Eigen::MatrixXd generated = state_action_inputs(batch.observations, batch.actions);
  last_ = train_discriminator(discriminator_, discriminator_adam_, expert_, generated, options_.discriminator_epochs,
                              options_.discriminator_minibatch, discriminator_stream_);
  batch.rewards = gail_rewards(discriminator_, generated);
}

GailReport GailTrainer::step() {
  GailReport report;
  report.generator = generator_->iterate();
  report.discriminator = last_;
  return report;
}

std::vector<Figure> generator_figures(const TrpoIterationReport& g, double expert_accuracy, double generated_accuracy) {
  const TrpoReport& u = g.update;
  return {{"return", g.mean_return, 3},
          {"reward", u.mean_reward, 4},
          {"d_expert_accuracy", expert_accuracy, 2},
          {"d_generated_accuracy", generated_accuracy, 2},
          {"kl", u.kl, 4},
          {"gain", u.surrogate_gain, 4},
          {"line_search_steps", static_cast<double>(u.line_search_steps), 0},
          {"entropy", u.entropy, 3},
          {"value_loss", u.value_loss, 4}};
}

IterationReport GailTrainer::iterate() {
  const GailReport r = step();
  return {r.generator.iteration,
          generator_figures(r.generator, r.discriminator.expert_accuracy, r.discriminator.generated_accuracy)};
}

Checkpoint GailTrainer::checkpoint() const {
  Checkpoint c = generator_->checkpoint();
  c.method = "gail";
  c.put_trained("discriminator", discriminator_, discriminator_adam_);
  c.put_stream("discriminator.shuffle", discriminator_stream_);
  return c;
}

kernel::Expected<void> GailTrainer::restore(const Checkpoint& c) {
  // The policy's shape first: a checkpoint made for other features says so, not that the discriminator differs.
  const PartRestore parts = PartRestore(c)
                                .network_shaped_like("policy", generator_->policy())
                                .trained("discriminator", discriminator_, discriminator_adam_)
                                .stream("discriminator.shuffle", discriminator_stream_);
  if (kernel::Expected<void> fits = parts.check(); !fits.ok()) return fits;
  if (kernel::Expected<void> restored = generator_->restore(c); !restored.ok()) return restored;
  parts.assign();
  return {};
}

TrainedResult GailTrainer::result() const {
  TrainedResult r;
  r.networks.push_back({"policy", generator_->policy(), options_.trainer.speed_scale_mps});
  return r;
}

std::uint64_t GailTrainer::weight_hash() const {
  kernel::CanonicalHasher hasher;
  hasher.add_u64(generator_->weight_hash());
  for (const Eigen::VectorXd* v :
       {&discriminator_.parameters(), &discriminator_adam_.first_moment(), &discriminator_adam_.second_moment()}) {
    hasher.add_u64(static_cast<std::uint64_t>(v->size()));
    for (Eigen::Index k = 0; k < v->size(); ++k) hasher.add_f64((*v)[k]);
  }
  hasher.add_u64(discriminator_adam_.steps());
  return hasher.digest();
}

// The row's factory (method_kinds.cpp): the expert's points as (features, action) columns.
TrainerOptions trainer_options(const MethodSetup& setup) {
  TrainerOptions options;
  options.seed = setup.seed;
  options.iterations = setup.iterations;
  options.threads = setup.threads;
  options.rollouts_per_iteration = setup.settings.integer("rollouts");
  options.speed_scale_mps = setup.speed_scale_mps;
  return options;
}

kernel::Expected<std::unique_ptr<Method>> make_gail(const MethodSetup& setup) {
  GailOptions options;
  options.trainer = trainer_options(setup);
  options.discriminator_epochs = setup.settings.integer("discriminator-epochs");
  options.discriminator_adam.learning_rate = setup.settings.number("discriminator-lr");
  return std::unique_ptr<Method>(std::make_unique<GailTrainer>(
      *setup.model, options,
      state_action_inputs(setup.expert.observations(), setup.expert.actions(setup.speed_scale_mps))));
}

}  // namespace learner
