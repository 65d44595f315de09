#include "commands/train_command.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "commands/method_options.hpp"
#include "commands/run_options.hpp"
#include "commands/two_step_expert.hpp"
#include "formats/expert_csv.hpp"
#include "formats/model_io.hpp"
#include "io/atomic_file.hpp"
#include "io/interruption.hpp"
#include "io/progress_line.hpp"
#include "io/value_or_throw.hpp"
#include "learner/eval/evaluation.hpp"
#include "learner/eval/released_metrics.hpp"
#include "learner/methods/krauss_calibration.hpp"
#include "learner/nets/float_mlp.hpp"
#include "learner/training/runner.hpp"

namespace imin_app {
namespace {

struct TrainOptions {
  std::string method;
  RunSpec spec;
  std::string expert;
  std::string expert_points = "sparse";
  std::uint64_t seed = 0;
  int iterations = 0;  // 0: the method's default
  int threads = 1;
  double speed_scale_mps = 20.0;
  TwoStepOptions two_step;
  std::string interpolator;
  bool resume = false;
  bool fresh = false;
  int curve_every = 0;                 // 0: no learning curve
  std::int64_t curve_episode_s = 500;  // --protocol paper: the released test's episode the curve measures over
  bool expert_from_first_step = false;
  std::string out;
  MethodOptionValues method_options;
  std::string protocol = "strict";  // paper: the released training of the adversarial methods (paper_training)
};

// The TRPO iterations of `episodes` episodes of `duration_s` seconds on the released schedule: the first episode
// whole, each later one in the windows of `window_s` seconds that end before it does (one iteration each).
int paper_iterations(int episodes, double duration_s, int window_s) {
  // The windows that end before the episode does (learner::TrainerOptions::window_ms), at least one.
  const auto windows = std::max(1, static_cast<int>(std::ceil(duration_s / static_cast<double>(window_s))) - 1);
  return 1 + (episodes - 1) * windows;
}

// The paper's released training (imitation/gail/main.py, issue 28) for a method of `kind`, as settings given
// unless the command line gives them: the cityflow speed executed and the policy's sample recorded, gamma 0, D
// (GAIL's, or ImIn-GAIL's InDNet) pretrained once by 500 Adam steps and then frozen, 30 episodes. The released steps
// are whole-batch; here each takes 2,048 generated points (a departure: whole batches of Hangzhou's 88,164 points cost
// 44 M sample passes, about 25 min for InDNet's 500 steps, against 1 M for these). TRPO stands in for the released
// PPO, on its schedule: episode 0 without an update, then an update every 50 simulated seconds (--update-window), so
// that --iterations counts episodes (paper_iterations). BC and the calibrations train as they always do (the
// released test caps them, not their training).
std::vector<std::pair<std::string, double>> paper_training(const learner::MethodKind& kind, TrainOptions& o,
                                                           bool iterations_given, bool teacher_forcing_given) {
  if (o.protocol != "paper" || !learner::has_option(kind, "gamma")) return {};
  if (!teacher_forcing_given) o.spec.policy_teacher_forced = true;  // --policy-teacher-forced=false keeps it off
  if (!iterations_given) o.iterations = 30;
  // Names a method lacks are skipped: GAIL takes the discriminator-*, ImIn-GAIL the indnet-* (its InDNet
  // pretrained and frozen the same way; the released ImIn variant's autoencoder on [s, a, s, a, dt] rows is not
  // built, docs/RESULTS.md).
  return {{"update-window", 50.0},
          {"gamma", 0.0},
          {"discriminator-rounds", 1.0},
          {"discriminator-steps", 500.0},
          {"discriminator-batch", 2048.0},
          {"indnet-rounds", 1.0},
          {"indnet-steps", 500.0},
          {"indnet-batch", 2048.0},
          {"indnet-lr", 0.001},
          {"released-variant", 1.0}};
}

// The run's method, checked against the other options.
const learner::MethodKind& checked_kind(const TrainOptions& o) {
  const learner::MethodKind* kind = learner::find_method(o.method);
  if (kind == nullptr) throw std::runtime_error("--method " + o.method + ": expected " + learner::method_names());
  if (o.resume && o.fresh) throw std::runtime_error("--resume and --fresh: expected one of them at most");
  if (o.expert_points != "sparse" && o.expert_points != "dense") {
    throw std::runtime_error("--expert-points " + o.expert_points + ": expected sparse or dense");
  }
  if (!o.two_step.fill.empty()) {
    if (o.two_step.fill != "interpolator" && o.two_step.fill != "linear") {
      throw std::runtime_error("--two-step " + o.two_step.fill + ": expected interpolator or linear");
    }
    if (!kind->two_step) {
      std::string takes;
      for (const learner::MethodKind& k : learner::builtin_methods())
        takes += k.two_step ? (takes.empty() ? "" : ", ") + k.name : "";
      throw std::runtime_error("--two-step: " + kind->name + " does not train on a filled expert; expected one of " +
                               takes);
    }
    if (o.expert_points != "sparse")
      throw std::runtime_error("--two-step: fills a sparse expert; expected --expert-points sparse");
  }
  if (!o.interpolator.empty() && o.two_step.fill != "interpolator" && !kind->starts_from_interpolator) {
    throw std::runtime_error(
        "--interpolator: used by --two-step interpolator and by imin-gail (its starting point) only");
  }
  return *kind;
}

// The learning curve's measure: every `every` iterations and at the last, the method's policy (or calibrated
// parameters) driven once on `model` and compared with `dense` as `imin eval` compares.
struct LearningCurve {
  const kernel::Model* model = nullptr;
  learner::ExpertTrajectories dense;
  learner::RecordingRule rule;
  int every = 0;
  // > 0: measure at the end of each episode of this many iterations after the first (iterations 1, 1 + n, ...), as
  // the released code tests the checkpoint it saves after each episode.
  std::uint64_t episode_iterations = 0;
  // The paper's protocol: the released test (the model capped, a draw of seed 500, the released metrics).
  bool released = false;
  learner::PolicyAction action;
  learner::ReleasedMetricOptions released_options;
};

std::vector<learner::Figure> curve_figures(const LearningCurve& curve, const learner::Method& method,
                                           std::uint64_t iteration) {
  if (curve.every <= 0) return {};
  const std::uint64_t period = curve.episode_iterations > 0 ? curve.episode_iterations : 0;
  const bool due = period > 0 ? (iteration - 1) % (period * static_cast<std::uint64_t>(curve.every)) == 0
                              : iteration % static_cast<std::uint64_t>(curve.every) == 0;
  if (!due && iteration != method.planned_iterations()) return {};
  const learner::TrainedResult result = method.result();
  kernel::Expected<learner::ExpertComparison> compared = kernel::Error{"no model"};
  if (result.krauss) {
    const kernel::Model calibrated = learner::with_krauss_parameters(
        *curve.model, {result.max_speed_mps, result.max_accel_mps2, result.max_decel_mps2});
    compared = learner::compare_with_expert(calibrated, nullptr, curve.dense, curve.rule);
  } else {
    const learner::FloatMlp policy = learner::to_float_mlp(result.networks.front().network);
    const nn::Model network = learner::float_model(policy, static_cast<float>(result.networks.front().output_scale));
    compared = learner::compare_with_expert(*curve.model, &network, curve.dense, curve.rule, curve.action);
  }
  if (!compared.ok()) return {{"curve_failed", 1.0, 0}};
  const learner::TrajectoryMetrics& m = compared.value().metrics;
  if (curve.released) {
    const learner::ExpertComparison& c = compared.value();
    const learner::ReleasedMetrics r =
        learner::released_metrics(c.expert, c.generated, learner::road_lengths_m(*curve.model), curve.released_options);
    return {{"curve_rmse_pos_km", r.rmse_pos, 4},
            {"curve_rmse_time_s", r.rmse_time_dense_s, 3},
            {"curve_rmse_speed_mps", r.rmse_speed_mps, 3},
            {"curve_strict_rmse_pos_km", m.rmse_pos_km, 4}};
  }
  return {{"curve_rmse_pos_km", m.rmse_pos_km, 4},
          {"curve_rmse_time_s", m.rmse_time_s, 3},
          {"curve_rmse_speed_mps", m.rmse_speed_mps, 3}};
}

// How the runner talks to the terminal: progress lines, notes on stderr, and a stop on SIGINT or SIGTERM.
learner::RunnerHooks hooks() {
  learner::RunnerHooks h;
  h.show = show_progress;
  h.note = [](const std::string& note) { std::fprintf(stderr, "%s\n", note.c_str()); };
  h.stop_requested = [] { return interruption_signal() != 0; };
  return h;
}

void train(const CLI::App& command, TrainOptions o) {
  const learner::MethodKind& kind = checked_kind(o);
  const std::vector<std::pair<std::string, double>> preset =
      paper_training(kind, o, command.count("--iterations") > 0, command.count("--policy-teacher-forced") > 0);
  install_interruption_handlers();
  const std::string expert_path = (std::filesystem::path(o.expert) / (o.expert_points + ".csv")).string();
  // The policy's model: the scenario with the policy driver (the network is given per run); the model covers the
  // expert's span (its spawns), then the rows are placed on it. Only a method that downsamples keeps the cameras.
  RunSpec spec = o.spec;
  spec.driver = "cityflow";
  if (!kind.needs_cameras) spec.cameras = "none";
  if (spec.duration_s <= 0.0) spec.duration_s = std::max(1.0, expert_last_time_s(expert_path) + 1.0);
  const PreparedRun prepared = value_or_throw(prepare_run(spec));
  learner::TrainLog header;
  header.identity = {{"method", kind.name},
                     {"scenario", o.spec.scenario},
                     {"seed", std::to_string(o.seed)},
                     {"scenario_seed", std::to_string(o.spec.seed)},
                     {"realisation", std::to_string(o.spec.realisation)},
                     {"policy_stop_lines", o.spec.policy_stop_lines ? "yes" : "no"},
                     {"expert", expert_path},
                     {"expert_hash", input_hash_hex(expert_path)},
                     {"duration_s", std::to_string(spec.duration_s)},
                     {"cityflow_version", o.spec.cityflow_version},
                     {"cameras", prepared.cameras}};
  // The paper's test cap in training (its released training executes CityFlow's speed instead, issue 28): recorded
  // only when set, so that the logs of runs without it keep their bytes.
  if (o.spec.cityflow_cap) header.identity.emplace_back("cityflow_cap", "yes");
  if (o.spec.policy_teacher_forced) header.identity.emplace_back("policy_teacher_forced", "yes");
  if (o.protocol != "strict") header.identity.emplace_back("protocol", o.protocol);
  learner::MethodSetup setup;
  setup.expert = value_or_throw(read_expert_csv(expert_path, prepared.model));
  kernel::Model model = prepared.model;
  model.driver = kernel::DriverKind::policy;
  if (!o.two_step.fill.empty()) {
    RunSpec seen = spec;
    seen.cameras = o.spec.cameras;  // a pretraining sees the expert's cameras (default: the scenario's)
    o.two_step.seed = o.seed;
    setup.expert = two_step_expert(o.two_step, seen, model.interval_ms, setup.expert, expert_path, &header);
  }
  header.identity.emplace_back("expert_points", std::to_string(setup.expert.points.size()));
  if (kind.trains == learner::Trains::krauss) {
    RunSpec krauss = spec;
    krauss.driver = "krauss1998";
    model = value_or_throw(prepare_run(krauss)).model;
  }
  learner::TrainableMlp start;
  if (!o.interpolator.empty() && kind.starts_from_interpolator) {
    const LoadedModelFile file = value_or_throw(load_model_file(o.interpolator));
    if (file.model.format != nn::NumberFormat::float32) {
      throw std::runtime_error(o.interpolator + ": an int16 interpolator; expected the float32 model to train on");
    }
    start = learner::from_float_mlp(file.model.mlp_f32());
    setup.start_interpolator = &start;
    header.identity.emplace_back("interpolator_start", o.interpolator + " " + input_hash_hex(o.interpolator));
  }
  setup.model = &model;
  setup.seed = o.seed;
  setup.iterations = o.iterations > 0 ? o.iterations : kind.default_iterations;  // given, or the protocol's
  setup.threads = o.threads;
  setup.speed_scale_mps = o.speed_scale_mps;
  setup.settings = method_settings(command, o.method_options, kind, preset);
  // On the released schedule --iterations counts episodes: the first whole, each later one window by window.
  const int window_s = learner::has_option(kind, "update-window") ? setup.settings.integer("update-window") : 0;
  const bool episodic = o.protocol == "paper" && window_s > 0;
  if (episodic) setup.iterations = paper_iterations(setup.iterations, spec.duration_s, window_s);
  for (const learner::MethodOption& option : kind.options) {
    header.identity.emplace_back(option.name, setting_text(option, setup.settings.number(option.name)));
  }
  header.iterations = setup.iterations;
  header.threads = o.threads;
  const std::unique_ptr<learner::Method> method =
      value_or_throw(kind.make(setup), o.interpolator.empty() ? "" : o.interpolator);
  for (const std::string& warning : method->warnings()) {
    std::fprintf(stderr, "warning: %s: %s\n", expert_path.c_str(), warning.c_str());
  }
  const std::string checkpoint_path = o.out + ".ckpt", log_path = o.out + ".train.log";
  create_parent_folder(o.out);
  const learner::Resume resume = o.resume  ? learner::Resume::always
                                 : o.fresh ? learner::Resume::never
                                           : learner::Resume::automatic;
  learner::RunnerHooks h = hooks();
  LearningCurve curve;
  kernel::Model curve_model;
  if (o.curve_every > 0) {
    // The curve drives the model the method trains on (the policy driver, or the krauss1998 driver for a
    // calibration) against the training expert's dense points.
    const std::string dense = (std::filesystem::path(o.expert) / "dense.csv").string();
    curve_model = model;
    curve.model = &curve_model;
    curve.dense = value_or_throw(read_expert_csv(dense, prepared.model));
    curve.rule.from_first_step = o.expert_from_first_step;
    curve.every = o.curve_every;
    if (o.protocol == "paper") {
      // The released test of each checkpoint (what the released code's test_all_iters does, and CFM-RS's choice of
      // its draw, on the test expert in its practice): capped, not teacher forced, a draw of seed 500, over its
      // episode; the policy driver, or the calibration's Krauss model.
      RunSpec tested = spec;
      tested.policy_teacher_forced = false;
      tested.cityflow_cap = true;
      tested.duration_s = std::max(spec.duration_s, static_cast<double>(o.curve_episode_s));
      if (kind.trains == learner::Trains::krauss) tested.driver = "krauss1998";
      curve_model = value_or_throw(prepare_run(tested)).model;
      if (kind.trains == learner::Trains::policy) curve_model.driver = kernel::DriverKind::policy;
      curve.released = true;
      if (episodic) {
        curve.episode_iterations = static_cast<std::uint64_t>(paper_iterations(2, spec.duration_s, window_s) -
                                                              1);  // the windows of one episode
      }
      curve.action = {true, 500};
      curve.released_options.episode_s = o.curve_episode_s;
      curve.released_options.interval_ms = curve_model.interval_ms;
    }
    h.measure = [&curve](const learner::Method& m, std::uint64_t k) { return curve_figures(curve, m, k); };
  }
  const learner::TrainingOutcome outcome =
      value_or_throw(learner::run_training(*method, kind, o.seed, header, checkpoint_path, log_path, resume, h));
  if (outcome.stopped) {
    throw Interrupted(interruption_signal(), checkpoint_path + " holds " + std::to_string(outcome.done) + " " +
                                                 kind.unit + "s; rerun the same command to continue");
  }
  const learner::TrainedResult result = method->result();
  if (!result.summary.empty()) show_progress("result:" + learner::figures_text(result.summary), true);
  std::printf("wrote %s (%s, %s)\n", write_trained_result(result, o.out).c_str(), checkpoint_path.c_str(),
              log_path.c_str());
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto o = std::make_shared<TrainOptions>();
  CLI::App* command = app.add_subcommand("train", "Train a model of how the expert drives (--method: " +
                                                      learner::method_names(learner::builtin_methods(), ", ") + ")");
  std::string methods;
  for (const learner::MethodKind& kind : learner::builtin_methods())
    methods += "\n  " + kind.name + ": " + kind.summary;
  command->add_option("--method", o->method, "The training method:" + methods)->required();
  add_scenario_options(*command, o->spec, ScenarioRole::expert);
  command->add_option("--expert", o->expert, "The expert's folder (sparse.csv, dense.csv)")->required();
  command->add_option("--expert-points", o->expert_points, "sparse (the paper's setting) or dense")
      ->default_str("sparse");
  command->add_option("--seed", o->seed, "Training seed")->default_str("0");
  command
      ->add_option("--iterations", o->iterations,
                   "GAIL iterations, BC epochs, CFM-RS draws or CFM-TS moves (default: the method's, 100; CFM-TS 30)")
      ->check(CLI::Range(1, 1000000));
  command->add_option("--threads", o->threads, "Rollout threads (results are the same for any count)")
      ->default_str("1")
      ->check(CLI::Range(1, 256));
  add_method_options(*command, o->method_options);
  command
      ->add_option("--protocol", o->protocol,
                   "strict (DESIGN.md's training) or paper: GAIL and ImIn-GAIL as the paper's released code trains "
                   "them (--policy-teacher-forced, --gamma 0, D pretrained once by 500 steps of 2,048 points, then "
                   "frozen, 30 iterations unless given); BC and the calibrations as always")
      ->check(CLI::IsMember({"strict", "paper"}))
      ->default_str("strict");
  add_two_step_options(*command, o->two_step, o->interpolator);
  add_cameras_option(*command, o->spec,
                     "imin-gail: the cameras that observed the expert, for the downsampler (default: the scenario's)");
  add_duration_option(*command, o->spec, "Seconds per rollout (default: the expert's span)");
  command->add_flag("--resume", o->resume,
                    "Continue from <out>.ckpt (a rerun of the same command does so by itself; this insists)");
  command->add_flag("--fresh", o->fresh, "Start over even if <out>.ckpt was left by the same command");
  command
      ->add_option("--curve-every", o->curve_every,
                   "A learning curve: every N iterations (and at the last) the model as it stands is evaluated "
                   "against the expert's dense.csv, as imin eval does, and train.log records curve_rmse_pos_km, "
                   "curve_rmse_time_s and curve_rmse_speed_mps (for tuning realisations; never select by it on "
                   "the evaluated expert)")
      ->check(CLI::Range(1, 1000000));
  command
      ->add_option("--curve-episode", o->curve_episode_s,
                   "--protocol paper: the curve is the released test of each checkpoint, or of each calibration draw "
                   "(capped, a Beta draw of seed 500, the released metrics over this many seconds); "
                   "curve_strict_rmse_pos_km beside it")
      ->check(CLI::Range(1, 1000000))
      ->default_str("500");
  command->add_flag("--expert-from-first-step", o->expert_from_first_step,
                    "The curve's dense.csv records a vehicle first after its first step (the paper's LA data)");
  command->add_option("--out", o->out, "The trained model (.imn; CFM-RS and CFM-TS: a Krauss parameter file)")
      ->required();
  command->callback([o, command] {
    o->two_step.interpolator = o->interpolator;
    o->two_step.speed_scale_mps = o->speed_scale_mps;
    o->two_step.out = o->out;
    train(*command, *o);
  });
}

}  // namespace imin_app
