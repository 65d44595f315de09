#include "learner/methods/adversarial_options.hpp"

#include "learner/methods/behavioural_cloning.hpp"
#include "learner/nets/discriminator.hpp"
#include "learner/streams.hpp"

namespace learner {

Eigen::MatrixXd generated_class(const Eigen::MatrixXd& inputs, const RolloutBatch& batch,
                                const AdversarialOptions& options) {
  if (!options.observation_matched) return inputs;
  Eigen::Index count = 0;
  for (const std::uint8_t s : batch.sighted) count += s != 0 ? 1 : 0;
  Eigen::MatrixXd out(inputs.rows(), count);
  Eigen::Index at = 0;
  for (std::size_t s = 0; s < batch.sighted.size(); ++s) {
    if (batch.sighted[s] != 0) out.col(at++) = inputs.col(static_cast<Eigen::Index>(s));
  }
  return out;
}

std::vector<double> adversarial_rewards(const Eigen::MatrixXd& z, const RolloutBatch& batch,
                                        const AdversarialOptions& options) {
  std::vector<double> r(static_cast<std::size_t>(z.cols()));
  for (Eigen::Index s = 0; s < z.cols(); ++s) {
    const auto k = static_cast<std::size_t>(s);
    if (options.sighted_rewards && batch.sighted[k] == 0) {
      r[k] = 0.0;
    } else if (options.reward == RewardForm::logit) {
      r[k] = z(0, s);
    } else {
      r[k] = gail_reward_of_logit(z(0, s));
    }
  }
  return r;
}

TrainableMlp warm_started_policy(const TrainableMlp& policy, const ExpertTrajectories& expert, double speed_scale_mps,
                                 int epochs, std::uint64_t seed, double learning_rate) {
  TrainableMlp out = policy;
  if (epochs <= 0) return out;
  Adam adam(out.parameter_count(), AdamOptions{learning_rate});
  kernel::random::RandomStream shuffle(seed, streams::kWarmStartShuffle);
  BcOptions bc;
  bc.epochs = epochs;
  train_bc(out, adam, expert.observations(), expert.actions(speed_scale_mps), bc, shuffle);
  return out;
}

}  // namespace learner
