// Training speed on one thread: one TRPO update (policy step and value fit) on 5,000 samples with the paper's
// 2 x 32 networks and Beta policy, the comparison DESIGN.md section 8 sets against Khrylx/PyTorch-RL; the update's
// parts as counters (FVP/CG, line search, value fit), one Fisher-vector product alone, and the seconds of one
// rollout of ring (300 s) and hangzhou_4x4 (300 s) with every vehicle driven by the policy.
#include <benchmark/benchmark.h>

#include "kernel/model_builder.hpp"
#include "kernel/random/samplers.hpp"
#include "kernel/spec/scenario_catalog.hpp"
#include "learner/distributions/beta_policy.hpp"
#include "learner/methods/gail_trainer.hpp"
#include "learner/nets/discriminator.hpp"
#include "learner/rl/trpo.hpp"

namespace {

constexpr std::size_t kSamples = 5000;

// 50 trajectories of 100 points with feature-like observations, actions from the policy, smooth rewards.
learner::RolloutBatch synthetic_batch(const learner::TrainableMlp& policy) {
  learner::RolloutBatch batch;
  kernel::random::RandomStream random(3, 1);
  batch.observations.resize(11, static_cast<Eigen::Index>(kSamples));
  for (Eigen::Index s = 0; s < batch.observations.cols(); ++s) {
    for (Eigen::Index f = 0; f < 11; ++f) batch.observations(f, s) = kernel::random::uniform01(random);
  }
  learner::MlpCache cache;
  policy.forward(batch.observations, &cache);
  for (const learner::BetaParams& p : learner::beta_params_of(cache)) {
    batch.actions.push_back(kernel::random::beta_variate(random, p.alpha, p.beta));
    batch.rewards.push_back(1.0 - batch.actions.back());
  }
  for (std::uint32_t t = 0; t < 50; ++t) {
    batch.trajectories.push_back(
        {0, t, t * 100u, 100u, t % 2 == 0 ? kernel::TrajectoryEnd::exit : kernel::TrajectoryEnd::time_limit});
  }
  batch.bootstrap_observations = Eigen::MatrixXd::Constant(11, 50, 0.5);
  return batch;
}

void BM_TrpoUpdate(benchmark::State& bench) {
  const learner::TrainableMlp initial_policy =
      learner::initial_trainable_mlp({11, 32, 32, 2}, nn::Activation::tanh, 1, 1);
  const learner::TrainableMlp initial_value =
      learner::initial_trainable_mlp({11, 32, 32, 1}, nn::Activation::tanh, 1, 2);
  const learner::RolloutBatch batch = synthetic_batch(initial_policy);
  double fvp = 0.0, line = 0.0, fit = 0.0;
  learner::TrpoWorkspace workspace;  // a training loop keeps it between updates
  for (auto _ : bench) {
    bench.PauseTiming();
    learner::TrainableMlp policy = initial_policy, value = initial_value;
    learner::Adam adam(value.parameter_count(), {});
    kernel::random::RandomStream shuffle(1, 1);
    bench.ResumeTiming();
    const learner::TrpoReport r = learner::trpo_update(policy, value, adam, batch, {}, shuffle, true, &workspace);
    fvp += r.seconds_fvp_cg;
    line += r.seconds_line_search;
    fit += r.seconds_value_fit;
    benchmark::DoNotOptimize(policy.parameters().data());
  }
  const double n = static_cast<double>(bench.iterations());
  bench.counters["fvp_cg_s"] = fvp / n;
  bench.counters["line_search_s"] = line / n;
  bench.counters["value_fit_s"] = fit / n;
  bench.SetItemsProcessed(bench.iterations() * static_cast<std::int64_t>(kSamples));
}
BENCHMARK(BM_TrpoUpdate)->Unit(benchmark::kMillisecond);

void BM_FisherVectorProduct(benchmark::State& bench) {
  const learner::TrainableMlp policy = learner::initial_trainable_mlp({11, 32, 32, 2}, nn::Activation::tanh, 1, 1);
  const learner::RolloutBatch batch = synthetic_batch(policy);
  learner::MlpCache cache;
  policy.forward(batch.observations, &cache);
  const Eigen::VectorXd v = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(policy.parameter_count()), 0.01);
  for (auto _ : bench) {
    Eigen::VectorXd fv = learner::fisher_vector_product(policy, cache, v, 0.1);
    benchmark::DoNotOptimize(fv.data());
  }
  bench.SetItemsProcessed(bench.iterations() * static_cast<std::int64_t>(kSamples));
}
BENCHMARK(BM_FisherVectorProduct)->Unit(benchmark::kMillisecond);

// GAIL's discriminator work of one iteration: 10 epochs of balanced minibatches of 32 over 5,000 generated
// samples against 1,500 expert samples (the PyTorch peer: 0.55 s, DESIGN.md section 8).
void BM_GailDiscriminator(benchmark::State& bench) {
  const learner::TrainableMlp policy = learner::initial_trainable_mlp({11, 32, 32, 2}, nn::Activation::tanh, 1, 1);
  const learner::RolloutBatch batch = synthetic_batch(policy);
  const Eigen::MatrixXd generated = learner::state_action_inputs(batch.observations, batch.actions);
  const Eigen::MatrixXd expert = generated.leftCols(1500).array() * 0.9;
  const learner::TrainableMlp initial = learner::initial_trainable_mlp({12, 32, 32, 1}, nn::Activation::tanh, 1, 5);
  for (auto _ : bench) {
    bench.PauseTiming();
    learner::TrainableMlp d = initial;
    learner::Adam adam(d.parameter_count(), {});
    kernel::random::RandomStream shuffle(1, 2);
    bench.ResumeTiming();
    const learner::DiscriminatorReport r = learner::train_discriminator(d, adam, expert, generated, 10, 32, shuffle);
    benchmark::DoNotOptimize(r.loss);
  }
  bench.SetItemsProcessed(bench.iterations() * static_cast<std::int64_t>(kSamples) * 10);
}
BENCHMARK(BM_GailDiscriminator)->Unit(benchmark::kMillisecond);

void BM_Rollout(benchmark::State& bench, const char* scenario) {
  kernel::ModelOptions options;
  options.driver = kernel::DriverKind::policy;
  options.duration_ms = 300'000;
  const kernel::Model model = kernel::build_model(kernel::spec::load_scenario(scenario).value(), options).value();
  learner::FloatMlp policy = learner::initial_mlp({11, 32, 32, 2}, nn::Activation::tanh, 9, 1);
  policy.biases[2] = {1.0f, 0.5f};
  learner::RolloutWorker worker(model);
  std::uint64_t seed = 0, samples = 0;
  for (auto _ : bench) {
    const learner::RolloutBatch batch = worker.run({learner::float_model(policy, 20.0f), true, ++seed}, 0);
    samples += batch.samples();
  }
  bench.SetItemsProcessed(static_cast<std::int64_t>(samples));  // vehicle-steps
}
// One whole GAIL iteration on the ring (300 s, 6,600 samples): rollout, discriminator (10 epochs, minibatch 32)
// and TRPO, reported as counters (the PyTorch peer: 0.84-0.92 s per whole update, DESIGN.md section 8).
void BM_GailIteration(benchmark::State& bench) {
  kernel::ModelOptions options;
  options.driver = kernel::DriverKind::policy;
  options.duration_ms = 300'000;
  const kernel::Model model = kernel::build_model(kernel::spec::load_scenario("ring").value(), options).value();
  learner::RolloutWorker worker(model);
  learner::FloatMlp behaviour = learner::initial_mlp({11, 32, 32, 2}, nn::Activation::tanh, 9, 1);
  const learner::RolloutBatch expert = worker.run({learner::float_model(behaviour, 20.0f), true, 99}, 0);
  const Eigen::MatrixXd expert_inputs =
      learner::state_action_inputs(expert.observations, expert.actions).leftCols(1500);
  learner::GailOptions gail;
  learner::GailTrainer trainer(model, gail, expert_inputs);
  double rollout = 0.0, discriminator = 0.0, update = 0.0;
  for (auto _ : bench) {
    const learner::GailReport r = trainer.step();
    rollout += r.generator.seconds_rollout;
    discriminator += r.generator.seconds_reward;
    update += r.generator.seconds_update;
  }
  const double n = static_cast<double>(bench.iterations());
  bench.counters["rollout_s"] = rollout / n;
  bench.counters["discriminator_s"] = discriminator / n;
  bench.counters["trpo_s"] = update / n;
}
BENCHMARK(BM_GailIteration)->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(BM_Rollout, ring, "ring")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Rollout, hangzhou_4x4, "hangzhou_4x4")->Unit(benchmark::kMillisecond);

}  // namespace
