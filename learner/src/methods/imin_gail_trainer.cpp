#include "learner/methods/imin_gail_trainer.hpp"

#include "hal/clock.hpp"
#include "kernel/canonical_hash.hpp"
#include "learner/data/gap_filling.hpp"
#include "learner/methods/gail_trainer.hpp"
#include "learner/methods/released_imin_gail.hpp"
#include "learner/nets/discriminator.hpp"
#include "learner/streams.hpp"

namespace learner {
namespace {

void add_vector(kernel::CanonicalHasher& hasher, const Eigen::VectorXd& v) {
  hasher.add_u64(static_cast<std::uint64_t>(v.size()));
  for (Eigen::Index k = 0; k < v.size(); ++k) hasher.add_f64(v[k]);
}

}  // namespace

Eigen::MatrixXd symmetric_generated_class(const InDNet& net, const Eigen::MatrixXd& points, const RolloutBatch& batch,
                                          const InterpolationSet& examples) {
  AdversarialOptions sighted;
  sighted.observation_matched = true;
  const Eigen::MatrixXd observed = generated_class(points, batch, sighted);
  const Eigen::MatrixXd filled =
      examples.size() > 0 ? net.interpolate(examples.inputs) : Eigen::MatrixXd(points.rows(), 0);
  Eigen::MatrixXd out(points.rows(), observed.cols() + filled.cols());
  out.leftCols(observed.cols()) = observed;
  out.rightCols(filled.cols()) = filled;
  return out;
}

ImInGailTrainer::ImInGailTrainer(const kernel::Model& model, ImInGailOptions options, const ExpertTrajectories& sparse)
    : options_(std::move(options)),
      gaps_(
          learner::expert_gaps(sparse, options_.trainer.speed_scale_mps, model.interval_ms, options_.indnet.gap_input)),
      expert_points_(expert_driving_points(sparse, options_.trainer.speed_scale_mps)),
      net_(options_.indnet, options_.trainer.seed),
      interpolator_adam_(net_.interpolator().parameter_count(), options_.indnet.adam),
      discriminator_adam_(net_.discriminator().parameter_count(), options_.indnet.discriminator_adam()),
      shuffle_(options_.trainer.seed, streams::kInDNetShuffle) {
  generator_ = std::make_unique<TrpoTrainer>(model, options_.trainer, [this](RolloutBatch& b) {
    // Algorithm 1: the rewards come from the discriminator as it is; InDNet learns from these rollouts after the
    // TRPO step.
    last_points_ = generated_driving_points(b);
    MlpCache cache;
    b.rewards = adversarial_rewards(net_.discriminator().forward(last_points_, &cache), b, options_.adversarial);
    last_batch_ = b;
  });
}

kernel::Expected<void> ImInGailTrainer::start_from_interpolator(const TrainableMlp& pretrained) {
  if (generator_->iteration() != 0)
    return kernel::Error{"the interpolator can be replaced before the first iteration only"};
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

ImInGailReport ImInGailTrainer::step() {
  ImInGailReport report;
  report.generator = generator_->iterate();
  const std::uint64_t start = hal::monotonic_ns();
  const InterpolationSet examples = downsample(last_batch_, last_points_, options_.indnet.gap_input);
  report.examples = examples.size();
  const Eigen::MatrixXd generated = options_.symmetric_generated
                                        ? symmetric_generated_class(net_, last_points_, last_batch_, examples)
                                        : generated_class(last_points_, last_batch_, options_.adversarial);
  // InDNet learns in the first indnet_rounds iterations only when that is set (the released code's pretrained, then
  // frozen, discriminator); a frozen round takes no step but still reports its accuracies.
  InDNetOptions indnet = options_.indnet;
  if (options_.indnet_rounds > 0 && generator_->iteration() > static_cast<std::uint64_t>(options_.indnet_rounds)) {
    indnet.epochs = indnet.steps = 0;
  }
  report.indnet = train_indnet(net_, interpolator_adam_, discriminator_adam_, generated, examples, gaps_.queries.inputs,
                               expert_points_, indnet, shuffle_);
  report.seconds_indnet = static_cast<double>(hal::monotonic_ns() - start) * 1e-9;
  last_batch_ = RolloutBatch{};
  last_points_.resize(0, 0);
  return report;
}

IterationReport ImInGailTrainer::iterate() {
  const ImInGailReport r = step();
  IterationReport out{r.generator.iteration,
                      generator_figures(r.generator, r.indnet.expert_accuracy, r.indnet.generated_accuracy)};
  out.figures.insert(out.figures.end(), {{"d_interpolated_accuracy", r.indnet.interpolated_accuracy, 2},
                                         {"d_observed_accuracy", r.indnet.observed_accuracy, 2},
                                         {"indnet_loss", r.indnet.loss.total, 4},
                                         {"indnet_interpolation_loss", r.indnet.loss.interpolation, 4},
                                         {"indnet_discrimination_loss", r.indnet.loss.discrimination, 4},
                                         {"interpolation_rmse_before", r.indnet.before.rmse, 4},
                                         {"interpolation_rmse_after", r.indnet.after.rmse, 4},
                                         {"interpolation_speed_rmse_mps", r.indnet.before.speed_rmse_mps, 3},
                                         {"examples", static_cast<double>(r.examples), 0}});
  return out;
}

Checkpoint ImInGailTrainer::checkpoint() const {
  Checkpoint c = generator_->checkpoint();
  c.method = "imin-gail";
  c.put_trained("interpolator", net_.interpolator(), interpolator_adam_);
  c.put_trained("indnet.discriminator", net_.discriminator(), discriminator_adam_);
  c.put_stream("indnet.shuffle", shuffle_);
  return c;
}

kernel::Expected<void> ImInGailTrainer::restore(const Checkpoint& c) {
  const PartRestore parts = PartRestore(c)
                                .network_shaped_like("policy", generator_->policy())
                                .trained("interpolator", net_.interpolator(), interpolator_adam_)
                                .trained("indnet.discriminator", net_.discriminator(), discriminator_adam_)
                                .stream("indnet.shuffle", shuffle_);
  if (kernel::Expected<void> fits = parts.check(); !fits.ok()) return fits;
  if (const std::string why = interpolator_structure_error(c.find("interpolator")->network); !why.empty()) {
    return kernel::Error{"the checkpoint's interpolator " + why};
  }
  if (kernel::Expected<void> restored = generator_->restore(c); !restored.ok()) return restored;
  parts.assign();
  return {};
}

TrainedResult ImInGailTrainer::result() const {
  TrainedResult r;
  r.networks.push_back({"policy", generator_->policy(), options_.trainer.speed_scale_mps});
  r.networks.push_back({"interpolator", net_.interpolator(), 1.0});
  return r;
}

std::vector<std::pair<std::string, std::string>> ImInGailTrainer::facts() const {
  return {{"expert_gap_points", std::to_string(gaps_.queries.size())},
          {"expert_vehicles", std::to_string(gaps_.vehicles)},
          {"expert_vehicles_without_gaps", std::to_string(gaps_.vehicles_without_gaps)}};
}

std::vector<std::string> ImInGailTrainer::warnings() const {
  const std::string why = vehicles_without_gaps_warning(gaps_);
  if (why.empty()) return {};
  return {why + " (their points still join the expert class)"};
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

// The row's factory (method_kinds.cpp): InDNet's options from the row's settings, its interpolator from the given
// start when there is one.
kernel::Expected<std::unique_ptr<Method>> make_imin_gail(const MethodSetup& setup) {
  const MethodSettings& s = setup.settings;
  if (s.flag("released-variant")) {  // the paper's released ImIn-GAIL (methods/released_imin_gail.hpp)
    ReleasedImInGailOptions released;
    released.trainer = trainer_options(setup);
    released.steps = s.integer("indnet-steps") > 0 ? s.integer("indnet-steps") : 500;
    released.minibatch = s.integer("indnet-batch");
    released.rounds = s.integer("indnet-rounds");
    released.adam.learning_rate = s.number("indnet-lr");
    auto method = std::make_unique<ReleasedImInGail>(*setup.model, released,
                                                     released_interpolation_rows(setup.expert, setup.speed_scale_mps));
    if (kernel::Expected<void> started = warm_start(*method, setup); !started.ok()) return started.error();
    return std::unique_ptr<Method>(std::move(method));
  }
  ImInGailOptions options;
  options.trainer = trainer_options(setup);
  options.indnet.lambda = s.number("lambda");
  options.indnet.gap_input = s.flag("gap-input");
  options.indnet.observed_expert = !s.flag("no-observed-expert");
  options.indnet.observed_share = s.number("observed-share");
  options.indnet.discrimination_into_interpolator = !s.flag("stop-discrimination-gradient");
  options.indnet.epochs = s.integer("indnet-epochs");
  options.indnet.adam.learning_rate = s.number("indnet-lr");
  options.indnet.steps = s.integer("indnet-steps");
  options.indnet.discriminator_learning_rate = s.number("indnet-discriminator-lr");
  options.indnet.minibatch = s.integer("indnet-batch");
  options.adversarial = adversarial_options(setup);
  options.symmetric_generated = s.flag("symmetric-generated");
  options.indnet_rounds = s.integer("indnet-rounds");
  auto method = std::make_unique<ImInGailTrainer>(*setup.model, options, setup.expert);
  if (kernel::Expected<void> started = warm_start(*method, setup); !started.ok()) return started.error();
  if (setup.start_interpolator != nullptr) {
    if (kernel::Expected<void> started = method->start_from_interpolator(*setup.start_interpolator); !started.ok()) {
      return started.error();
    }
  }
  return std::unique_ptr<Method>(std::move(method));
}

}  // namespace learner
