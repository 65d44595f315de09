#include "learner/methods/released_imin_gail.hpp"

#include "kernel/canonical_hash.hpp"
#include "learner/streams.hpp"

namespace learner {

ReleasedImInGail::ReleasedImInGail(const kernel::Model& model, ReleasedImInGailOptions options,
                                   Eigen::MatrixXd expert_rows)
    : options_(std::move(options)),
      expert_(std::move(expert_rows)),
      net_(initial_reconstruction_discriminator(static_cast<std::uint32_t>(expert_.rows()), options_.hidden,
                                                options_.trainer.seed)),
      reconstruction_adam_(net_.reconstruction.parameter_count(), options_.adam),
      discriminator_adam_(net_.discriminator.parameter_count(), options_.adam),
      shuffle_(options_.trainer.seed, streams::kReconstructionShuffle) {
  generator_ = std::make_unique<TrpoTrainer>(model, options_.trainer, [this](RolloutBatch& b) { reward(b); });
}

void ReleasedImInGail::reward(RolloutBatch& batch) {
  const Eigen::MatrixXd rows = generated_interpolation_rows(state_action_inputs(batch.observations, batch.actions));
  const bool learns = options_.rounds <= 0 || generator_->iteration() < static_cast<std::uint64_t>(options_.rounds);
  last_ = train_reconstruction_discriminator(net_, reconstruction_adam_, discriminator_adam_, expert_, rows,
                                             learns ? options_.steps : 0, options_.minibatch, shuffle_);
  const Eigen::MatrixXd z = reconstruction_logits(net_, rows);
  batch.rewards.resize(static_cast<std::size_t>(z.cols()));
  for (Eigen::Index s = 0; s < z.cols(); ++s)
    batch.rewards[static_cast<std::size_t>(s)] = gail_reward_of_logit(z(0, s));
}

IterationReport ReleasedImInGail::iterate() {
  const TrpoIterationReport g = generator_->iterate();
  IterationReport out{g.iteration, generator_figures(g, last_.expert_accuracy, last_.generated_accuracy)};
  out.figures.push_back({"d_loss", last_.loss, 4});
  return out;
}

Checkpoint ReleasedImInGail::checkpoint() const {
  Checkpoint c = generator_->checkpoint();
  c.method = "imin-gail";
  c.put_trained("reconstruction", net_.reconstruction, reconstruction_adam_);
  c.put_trained("discriminator", net_.discriminator, discriminator_adam_);
  c.put_stream("discriminator.shuffle", shuffle_);
  return c;
}

kernel::Expected<void> ReleasedImInGail::restore(const Checkpoint& c) {
  const PartRestore parts = PartRestore(c)
                                .network_shaped_like("policy", generator_->policy())
                                .trained("reconstruction", net_.reconstruction, reconstruction_adam_)
                                .trained("discriminator", net_.discriminator, discriminator_adam_)
                                .stream("discriminator.shuffle", shuffle_);
  if (kernel::Expected<void> fits = parts.check(); !fits.ok()) return fits;
  if (kernel::Expected<void> restored = generator_->restore(c); !restored.ok()) return restored;
  parts.assign();
  return {};
}

TrainedResult ReleasedImInGail::result() const {
  TrainedResult r;
  r.networks.push_back({"policy", generator_->policy(), options_.trainer.speed_scale_mps});
  return r;
}

std::uint64_t ReleasedImInGail::weight_hash() const {
  kernel::CanonicalHasher hasher;
  hasher.add_u64(generator_->weight_hash());
  for (const Eigen::VectorXd* v : {&net_.reconstruction.parameters(), &net_.discriminator.parameters(),
                                   &reconstruction_adam_.first_moment(), &reconstruction_adam_.second_moment(),
                                   &discriminator_adam_.first_moment(), &discriminator_adam_.second_moment()}) {
    hasher.add_u64(static_cast<std::uint64_t>(v->size()));
    for (Eigen::Index k = 0; k < v->size(); ++k) hasher.add_f64((*v)[k]);
  }
  hasher.add_u64(reconstruction_adam_.steps());
  hasher.add_u64(discriminator_adam_.steps());
  return hasher.digest();
}

}  // namespace learner
