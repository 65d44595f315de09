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

Eigen::MatrixXd GailTrainer::generated_pool(const Eigen::MatrixXd& generated) {
  if (options_.replay_rounds <= 1) return generated;
  Eigen::Index columns = generated.cols();
  for (const Eigen::MatrixXd& round : replay_) columns += round.cols();
  Eigen::MatrixXd pool(generated.rows(), columns);
  Eigen::Index at = 0;
  for (const Eigen::MatrixXd& round : replay_) {
    pool.middleCols(at, round.cols()) = round;
    at += round.cols();
  }
  pool.rightCols(generated.cols()) = generated;
  replay_.push_back(generated);
  while (replay_.size() + 1 > static_cast<std::size_t>(options_.replay_rounds)) replay_.pop_front();
  return pool;
}

void GailTrainer::reward(RolloutBatch& batch) {
  const Eigen::MatrixXd inputs = state_action_inputs(batch.observations, batch.actions);
  const Eigen::MatrixXd pool = generated_pool(generated_class(inputs, batch, options_.adversarial));
  // Learning only in the first discriminator_rounds iterations (the released code's pretrained, then frozen, D).
  bool frozen = options_.discriminator_rounds > 0 &&
                generator_->iteration() >= static_cast<std::uint64_t>(options_.discriminator_rounds);
  if (!frozen && options_.freeze_accuracy <= 1.0) {
    double e = 0.0, g = 0.0;
    discriminator_accuracies(discriminator_, expert_, pool, &e, &g);
    frozen = e >= options_.freeze_accuracy && g >= options_.freeze_accuracy;
  }
  DiscriminatorSchedule schedule = options_.discriminator;
  if (frozen) schedule.epochs = schedule.steps = 0;
  last_ = train_discriminator(discriminator_, discriminator_adam_, expert_, pool, schedule, discriminator_stream_);
  MlpCache cache;
  const Eigen::MatrixXd& z = discriminator_.forward(inputs, &cache);
  if (options_.discriminator.regularisers.objective == DiscriminatorObjective::wasserstein) {
    // The critic's score itself is the reward (where it is given), scaled by its running deviation (PS-GAIL).
    AdversarialOptions score = options_.adversarial;
    score.reward = RewardForm::logit;
    batch.rewards = adversarial_rewards(z, batch, score);
    reward_scale_.apply(batch.rewards);
  } else {
    batch.rewards = adversarial_rewards(z, batch, options_.adversarial);
  }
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
  if (options_.replay_rounds > 1) {
    const auto rows = static_cast<std::uint64_t>(expert_.rows());
    std::vector<double> sizes, values;
    for (const Eigen::MatrixXd& round : replay_) {
      sizes.push_back(static_cast<double>(round.cols()));
      values.insert(values.end(), round.data(), round.data() + round.size());  // column-major: a sample per row
    }
    c.put_table("discriminator.replay_sizes", 1, sizes);
    c.put_table("discriminator.replay", rows, values);
  }
  if (options_.discriminator.regularisers.objective == DiscriminatorObjective::wasserstein) {
    c.put_table("reward.scale", 3, reward_scale_.state());
  }
  return c;
}

kernel::Expected<void> GailTrainer::restore(const Checkpoint& c) {
  // The policy's shape first: a checkpoint made for other features says so, not that the discriminator differs.
  const PartRestore parts = PartRestore(c)
                                .network_shaped_like("policy", generator_->policy())
                                .trained("discriminator", discriminator_, discriminator_adam_)
                                .stream("discriminator.shuffle", discriminator_stream_);
  if (kernel::Expected<void> fits = parts.check(); !fits.ok()) return fits;
  std::deque<Eigen::MatrixXd> replay;
  if (options_.replay_rounds > 1) {
    const kernel::Expected<std::vector<double>> sizes = c.table("discriminator.replay_sizes", 1);
    if (!sizes.ok()) return sizes.error();
    const auto rows = static_cast<std::uint64_t>(expert_.rows());
    const kernel::Expected<std::vector<double>> values = c.table("discriminator.replay", rows);
    if (!values.ok()) return values.error();
    std::size_t at = 0;
    for (const double size : sizes.value()) {
      const auto n = static_cast<std::size_t>(size);
      if (size < 0.0 || static_cast<double>(n) != size || (values.value().size() - at) / rows < n)
        return kernel::Error{"the checkpoint's discriminator.replay does not hold the rounds its sizes name"};
      replay.emplace_back(Eigen::Map<const Eigen::MatrixXd>(values.value().data() + at, static_cast<Eigen::Index>(rows),
                                                            static_cast<Eigen::Index>(n)));
      at += n * rows;
    }
    if (at != values.value().size())
      return kernel::Error{"the checkpoint's discriminator.replay holds more than its sizes name"};
  }
  std::vector<double> scale;
  if (options_.discriminator.regularisers.objective == DiscriminatorObjective::wasserstein) {
    kernel::Expected<std::vector<double>> state = c.table("reward.scale", 3);
    if (!state.ok()) return state.error();
    scale = state.value();
  }
  if (kernel::Expected<void> restored = generator_->restore(c); !restored.ok()) return restored;
  parts.assign();
  replay_ = std::move(replay);
  if (!scale.empty()) reward_scale_.restore(scale);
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
  for (const Eigen::MatrixXd& round : replay_) {
    hasher.add_u64(static_cast<std::uint64_t>(round.size()));
    for (Eigen::Index k = 0; k < round.size(); ++k) hasher.add_f64(round.data()[k]);
  }
  if (options_.discriminator.regularisers.objective == DiscriminatorObjective::wasserstein) {
    for (const double v : reward_scale_.state()) hasher.add_f64(v);
  }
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
  options.trpo.policy_steps = setup.settings.integer("policy-steps");
  options.trpo.bootstrap_exits = setup.settings.flag("bootstrap-exits");
  options.trpo.gamma = setup.settings.number("gamma");
  options.window_ms = static_cast<std::int64_t>(setup.settings.integer("update-window")) * 1000;
  return options;
}

AdversarialOptions adversarial_options(const MethodSetup& setup) {
  AdversarialOptions options;
  options.observation_matched = setup.settings.flag("observation-matched");
  options.sighted_rewards = setup.settings.flag("sighted-rewards");
  options.reward = setup.settings.flag("logit-reward") ? RewardForm::logit : RewardForm::gail;
  options.warm_start_epochs = setup.settings.integer("warm-start-epochs");
  options.warm_start_lr = setup.settings.number("warm-start-lr");
  return options;
}

kernel::Expected<void> warm_start(TrpoImitation& method, const MethodSetup& setup) {
  const AdversarialOptions options = adversarial_options(setup);
  if (options.warm_start_epochs <= 0) return {};
  return method.start_policy_from(warm_started_policy(*method.policy(), setup.expert, setup.speed_scale_mps,
                                                      options.warm_start_epochs, setup.seed, options.warm_start_lr));
}

kernel::Expected<std::unique_ptr<Method>> make_gail(const MethodSetup& setup) {
  const MethodSettings& s = setup.settings;
  GailOptions options;
  options.trainer = trainer_options(setup);
  options.adversarial = adversarial_options(setup);
  options.discriminator.epochs = s.integer("discriminator-epochs");
  options.discriminator.steps = s.integer("discriminator-steps");
  options.discriminator.minibatch = s.integer("discriminator-batch");
  options.discriminator.regularisers.entropy_bonus = s.number("discriminator-entropy");
  options.discriminator.regularisers.gradient_penalty = s.number("gradient-penalty");
  if (s.flag("wasserstein-critic")) options.discriminator.regularisers.objective = DiscriminatorObjective::wasserstein;
  options.discriminator_adam.learning_rate = s.number("discriminator-lr");
  options.replay_rounds = s.integer("discriminator-replay");
  options.freeze_accuracy = s.number("discriminator-freeze");
  options.discriminator_rounds = s.integer("discriminator-rounds");
  auto method = std::make_unique<GailTrainer>(
      *setup.model, options,
      state_action_inputs(setup.expert.observations(), setup.expert.actions(setup.speed_scale_mps)));
  if (kernel::Expected<void> started = warm_start(*method, setup); !started.ok()) return started.error();
  return std::unique_ptr<Method>(std::move(method));
}

}  // namespace learner
