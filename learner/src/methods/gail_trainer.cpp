#include "learner/methods/gail_trainer.hpp"

#include "kernel/canonical_hash.hpp"
#include "kernel/observation_features.hpp"

namespace learner {
namespace {

constexpr std::uint64_t kDiscriminatorInitStream = 0x7464'6973'6372'0005ull;
constexpr std::uint64_t kDiscriminatorStream = 0x7464'6973'6372'0006ull;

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
                                           kDiscriminatorInitStream)),
      discriminator_adam_(discriminator_.parameter_count(), options_.discriminator_adam),
      discriminator_stream_(options_.trainer.seed, kDiscriminatorStream),
      generator_(std::make_unique<TrpoTrainer>(model, options_.trainer, [this](RolloutBatch& b) { reward(b); })) {}

void GailTrainer::reward(RolloutBatch& batch) {
  const Eigen::MatrixXd generated = state_action_inputs(batch.observations, batch.actions);
  last_ = train_discriminator(discriminator_, discriminator_adam_, expert_, generated, options_.discriminator_epochs,
                              options_.discriminator_minibatch, discriminator_stream_);
  batch.rewards = gail_rewards(discriminator_, generated);
}

GailReport GailTrainer::iterate() {
  GailReport report;
  report.generator = generator_->iterate();
  report.discriminator = last_;
  return report;
}

TrainingCheckpoint GailTrainer::checkpoint() const {
  TrainingCheckpoint c = generator_->checkpoint();
  c.method = "gail";
  c.auxiliary.push_back(auxiliary_network(discriminator_, discriminator_adam_, discriminator_stream_));
  return c;
}

kernel::Expected<void> GailTrainer::restore(const TrainingCheckpoint& c) {
  if (const std::string why = resume_mismatch(c, "gail", generator_->policy(), {{&discriminator_, "discriminator"}});
      !why.empty()) {
    return kernel::Error{why};
  }
  if (kernel::Expected<void> restored = generator_->restore(c); !restored.ok()) return restored;
  const AuxiliaryNetwork& d = c.auxiliary[0];
  discriminator_ = d.network;
  discriminator_adam_.restore(d.adam_steps, d.adam_first, d.adam_second);
  discriminator_stream_ = d.stream;
  return {};
}

std::uint64_t GailTrainer::weight_hash() const {
  kernel::CanonicalHasher hasher;
  hasher.add_u64(generator_->weight_hash());
  for (const Eigen::VectorXd* v : {&discriminator_.parameters(), &discriminator_adam_.first_moment(),
                                   &discriminator_adam_.second_moment()}) {
    hasher.add_u64(static_cast<std::uint64_t>(v->size()));
    for (Eigen::Index k = 0; k < v->size(); ++k) hasher.add_f64((*v)[k]);
  }
  hasher.add_u64(discriminator_adam_.steps());
  return hasher.digest();
}

}  // namespace learner
