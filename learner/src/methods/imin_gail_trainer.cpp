#include "learner/methods/imin_gail_trainer.hpp"

#include "hal/clock.hpp"
#include "kernel/canonical_hash.hpp"
#include "learner/nets/discriminator.hpp"

namespace learner {
namespace {

constexpr std::uint64_t kInDNetShuffleStream = 0x696e'646e'6574'0003ull;

void add_vector(kernel::CanonicalHasher& hasher, const Eigen::VectorXd& v) {
  hasher.add_u64(static_cast<std::uint64_t>(v.size()));
  for (Eigen::Index k = 0; k < v.size(); ++k) hasher.add_f64(v[k]);
}

}  // namespace

ImInGailTrainer::ImInGailTrainer(const kernel::Model& model, ImInGailOptions options, const ExpertTrajectories& sparse)
    : options_(std::move(options)),
      gaps_(learner::expert_gaps(sparse, options_.trainer.speed_scale_mps, model.interval_ms, options_.indnet.gap_input)),
      expert_points_(expert_driving_points(sparse, options_.trainer.speed_scale_mps)),
      net_(options_.indnet, options_.trainer.seed),
      interpolator_adam_(net_.interpolator().parameter_count(), options_.indnet.adam),
      discriminator_adam_(net_.discriminator().parameter_count(), options_.indnet.adam),
      shuffle_(options_.trainer.seed, kInDNetShuffleStream),
      generator_(std::make_unique<TrpoTrainer>(model, options_.trainer, [this](RolloutBatch& b) {
        // Algorithm 1: the rewards come from the discriminator as it is; InDNet learns from these rollouts after
        // the TRPO step.
        last_points_ = generated_driving_points(b);
        b.rewards = gail_rewards(net_.discriminator(), last_points_);
        last_batch_ = b;
      })) {}

kernel::Expected<void> ImInGailTrainer::start_from_interpolator(const TrainableMlp& pretrained) {
  if (generator_->iteration() != 0) return kernel::Error{"the interpolator can be replaced before the first iteration only"};
  if (std::string why = layer_mismatch(pretrained, net_.interpolator(), "interpolator"); !why.empty()) {
    const std::string checkpoint = "the checkpoint's ";
    if (why.rfind(checkpoint, 0) == 0) why = "the given " + why.substr(checkpoint.size());
    return kernel::Error{why};
  }
  if (const std::string why = interpolator_structure_error(pretrained); !why.empty()) {
    return kernel::Error{"the interpolator " + why};
  }
  net_.interpolator() = pretrained;
  return {};
}

ImInGailReport ImInGailTrainer::iterate() {
  ImInGailReport report;
  report.generator = generator_->iterate();
  const std::uint64_t start = hal::monotonic_ns();
  const InterpolationSet examples = downsample(last_batch_, last_points_, options_.indnet.gap_input);
  report.examples = examples.size();
  report.indnet = train_indnet(net_, interpolator_adam_, discriminator_adam_, last_points_, examples,
                               gaps_.queries.inputs, expert_points_, options_.indnet, shuffle_);
  report.seconds_indnet = static_cast<double>(hal::monotonic_ns() - start) * 1e-9;
  last_batch_ = RolloutBatch{};
  last_points_.resize(0, 0);
  return report;
}

TrainingCheckpoint ImInGailTrainer::checkpoint() const {
  TrainingCheckpoint c = generator_->checkpoint();
  c.method = "imin-gail";
  c.auxiliary.push_back(auxiliary_network(net_.interpolator(), interpolator_adam_, shuffle_));
  c.auxiliary.push_back(auxiliary_network(net_.discriminator(), discriminator_adam_, shuffle_));
  return c;
}

kernel::Expected<void> ImInGailTrainer::restore(const TrainingCheckpoint& c) {
  if (const std::string why = resume_mismatch(c, "imin-gail", generator_->policy(),
                                              {{&net_.interpolator(), "interpolator"}, {&net_.discriminator(), "discriminator"}});
      !why.empty()) {
    return kernel::Error{why};
  }
  if (const std::string why = interpolator_structure_error(c.auxiliary[0].network); !why.empty()) {
    return kernel::Error{"the checkpoint's interpolator " + why};
  }
  if (kernel::Expected<void> restored = generator_->restore(c); !restored.ok()) return restored;
  net_.interpolator() = c.auxiliary[0].network;
  interpolator_adam_.restore(c.auxiliary[0].adam_steps, c.auxiliary[0].adam_first, c.auxiliary[0].adam_second);
  net_.discriminator() = c.auxiliary[1].network;
  discriminator_adam_.restore(c.auxiliary[1].adam_steps, c.auxiliary[1].adam_first, c.auxiliary[1].adam_second);
  shuffle_ = c.auxiliary[0].stream;
  return {};
}

std::uint64_t ImInGailTrainer::weight_hash() const {
  kernel::CanonicalHasher hasher;
  hasher.add_u64(generator_->weight_hash());
  for (const TrainableMlp* n : {&net_.interpolator(), &net_.discriminator()}) add_vector(hasher, n->parameters());
  for (const Adam* a : {&interpolator_adam_, &discriminator_adam_}) {
    add_vector(hasher, a->first_moment());
    add_vector(hasher, a->second_moment());
    hasher.add_u64(a->steps());
  }
  return hasher.digest();
}

}  // namespace learner
