#include "train_command.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "calibration_checkpoint.hpp"
#include "expert_csv.hpp"
#include "filled_gaps.hpp"
#include "interruption.hpp"
#include "learner/data/interpolator_pretraining.hpp"
#include "model_io.hpp"
#include "krauss_model_file.hpp"
#include "learner/methods/krauss_calibration.hpp"
#include "hal/clock.hpp"
#include "hal/file.hpp"
#include "kernel/canonical_hash.hpp"
#include "kernel/spec/cityflow_scenario.hpp"
#include "learner/methods/behavioural_cloning.hpp"
#include "learner/methods/gail_trainer.hpp"
#include "learner/methods/imin_gail_trainer.hpp"
#include "run_spec.hpp"

namespace imin_app {
namespace {

struct TrainOptions {
  std::string method;
  RunSpec spec;
  std::string expert;
  std::string expert_points = "sparse";
  std::uint64_t seed = 0;
  int iterations = 100;
  int threads = 1;
  int rollouts = 1;
  double speed_scale_mps = 20.0;
  int discriminator_epochs = 10;
  double discriminator_learning_rate = 1e-3;
  learner::InDNetOptions indnet;
  bool no_observed_expert = false;
  bool stop_discrimination_gradient = false;
  std::string two_step;
  std::string interpolator;
  int interpolator_epochs = 50;              // chosen on the tuning expert (ring, scenario seed 2) over 20 and lr 1e-4
  double interpolator_learning_rate = 1e-3;
  bool resume = false;
  bool fresh = false;
  std::string out;
};

void write_or_throw(const std::string& path, const std::string& text) {
  const hal::FileResult result = hal::write_file_atomically(path.c_str(), text.data(), text.size());
  if (!result.ok) throw std::runtime_error(path + ": cannot write: " + result.reason);
}

std::string hash_hex(const std::string& path) {
  kernel::Expected<std::string> text = kernel::spec::read_text_file(path);
  if (!text.ok()) return "unreadable";
  kernel::CanonicalHasher hasher;
  hasher.add_bytes(text.value().data(), text.value().size());
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hasher.digest()));
  return hex;
}

void write_model(const std::string& path, const learner::TrainableMlp& policy, double scale) {
  const learner::FloatMlp f = learner::to_float_mlp(policy);
  std::string bytes(nn::model_file_bytes(f.mlp()), '\0');
  nn::write_model(f.mlp(), static_cast<float>(scale), reinterpret_cast<std::uint8_t*>(bytes.data()), bytes.size());
  write_or_throw(path, bytes);
}

// Where ImIn-GAIL writes its trained interpolator: beside the policy, `<out without .imn>.interpolator.imn`.
std::string interpolator_model_path(const std::string& out) {
  const std::string stem = out.size() > 4 && out.compare(out.size() - 4, 4, ".imn") == 0 ? out.substr(0, out.size() - 4) : out;
  return stem + ".interpolator.imn";
}

// One line per iteration: rewritten in place on a terminal, plain lines otherwise.
void show(const std::string& line, bool last) {
  if (isatty(2) != 0) {
    std::fprintf(stderr, "\r%-110s%s", line.c_str(), last ? "\n" : "");
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
}

// The log of the run being resumed, or `fresh` when it has none.
std::string previous_log(const std::string& path, const std::string& fresh) {
  kernel::Expected<std::string> previous = kernel::spec::read_text_file(path);
  return previous.ok() ? previous.value() : fresh;
}

// The log's lines that say what was trained, for comparing two runs: without `iterations` (a rerun may ask for
// more) and `threads` (results are the same for any count).
std::string training_identity(const std::string& log) {
  std::string out;
  std::size_t begin = 0;
  while (begin < log.size()) {
    std::size_t end = log.find('\n', begin);
    end = end == std::string::npos ? log.size() : end + 1;
    const std::string_view line(log.data() + begin, end - begin);
    if (line.substr(0, 11) != "iterations " && line.substr(0, 8) != "threads ") out.append(line);
    begin = end;
  }
  return out;
}

// Whether to continue from the checkpoint: always with --resume, never with --fresh, and otherwise when the
// checkpoint is there and the log beside it starts as this command's (`header`): rerunning an interrupted command
// continues it.
bool continue_from_checkpoint(const TrainOptions& o, const std::string& checkpoint_path, const std::string& log_path,
                              const std::string& header) {
  if (o.resume) return true;
  if (o.fresh || !std::filesystem::exists(checkpoint_path)) return false;
  const kernel::Expected<std::string> previous = kernel::spec::read_text_file(log_path);
  const std::string identity = training_identity(header);
  if (previous.ok() && training_identity(previous.value()).compare(0, identity.size(), identity) == 0) {
    std::fprintf(stderr, "imin train: continuing from %s, left by the same command (--fresh starts over)\n",
                 checkpoint_path.c_str());
    return true;
  }
  std::fprintf(stderr, "imin train: %s was left by a different command (see %s); starting over\n",
               checkpoint_path.c_str(), log_path.c_str());
  return false;
}

// What an interrupted run keeps: the checkpoint after `done` iterations (epochs, evaluations).
std::string kept_checkpoint(const std::string& checkpoint_path, const std::string& unit, std::size_t done) {
  return checkpoint_path + " holds " + std::to_string(done) + " " + unit + "; rerun the same command to continue";
}

// Training that diverged (a weight NaN or infinite) stops before its checkpoint is overwritten.
void require_finite(const learner::TrainableMlp& policy, const std::string& checkpoint_path, const std::string& unit,
                    int k) {
  if (policy.parameters().allFinite()) return;
  throw std::runtime_error("training diverged at " + unit + " " + std::to_string(k) +
                           ": the policy's weights are no longer finite; " + checkpoint_path + " keeps " + unit + " " +
                           std::to_string(k - 1));
}

std::string eta(double elapsed_s, int done, int total) {
  char text[64];
  const double left = done > 0 ? elapsed_s / done * (total - done) : 0.0;
  std::snprintf(text, sizeof text, "%.0f s, ETA %.0f s", elapsed_s, left);
  return text;
}

// The two-step variants' expert: the sparse `expert` with its gaps filled by a pretrained interpolator (the one
// given, or one trained here on a default-Krauss simulation of the scenario seen by the same cameras, written
// beside the output) or linearly; what was done goes to `log`.
learner::ExpertTrajectories two_step_expert(const TrainOptions& o, const RunSpec& spec, const kernel::Model& model,
                                            const learner::ExpertTrajectories& expert, const std::string& expert_path,
                                            std::string* log) {
  *log += "two_step " + o.two_step + "\n";
  LoadedModelFile file;
  if (o.two_step == "interpolator") {
    if (!o.interpolator.empty()) {
      kernel::Expected<LoadedModelFile> loaded = load_model_file(o.interpolator);
      if (!loaded.ok()) throw std::runtime_error(loaded.error().message);
      file = std::move(loaded).value();
      *log += "interpolator " + o.interpolator + " " + hash_hex(o.interpolator) + "\n";
    } else {
      RunSpec krauss = spec;
      krauss.driver = "krauss1998";
      krauss.cameras = o.spec.cameras;  // the expert's cameras (default: the scenario's)
      kernel::Expected<PreparedRun> run = prepare_run(krauss);
      if (!run.ok()) throw std::runtime_error(run.error().message);
      learner::InDNetOptions options;
      options.epochs = o.interpolator_epochs;
      options.adam.learning_rate = o.interpolator_learning_rate;
      const learner::PretrainedInterpolator pre =
          learner::pretrain_interpolator(run.value().model, options, o.seed, o.speed_scale_mps);
      const std::string path = interpolator_model_path(o.out);
      write_model(path, pre.net.interpolator(), 1.0);
      char line[300];
      std::snprintf(line, sizeof line,
                    "interpolator pretrained on krauss1998 (cameras %s): %zu examples, %d epochs, lr %g, rmse %.4f -> %.4f "
                    "(speed %.3f -> %.3f m/s), written to %s\n",
                    run.value().cameras.c_str(), pre.examples, o.interpolator_epochs, o.interpolator_learning_rate,
                    pre.before.rmse, pre.after.rmse, pre.before.speed_rmse_mps, pre.after.speed_rmse_mps, path.c_str());
      *log += line;
      std::fputs(line, stderr);
      // Read back, so that a pretrained and a given interpolator fill the gaps alike: as an .imn through nn/.
      kernel::Expected<LoadedModelFile> loaded = load_model_file(path);
      if (!loaded.ok()) throw std::runtime_error(loaded.error().message);
      file = std::move(loaded).value();
    }
  }
  kernel::Expected<FilledGaps> filled =
      fill_expert_gaps(o.two_step == "interpolator" ? "indnet" : "linear", expert, model.interval_ms,
                       o.two_step == "interpolator" ? &file.model : nullptr, o.interpolator, o.speed_scale_mps);
  if (!filled.ok()) throw std::runtime_error(filled.error().message);
  const FilledGaps& f = filled.value();
  if (const std::string warning = vehicles_without_gaps_warning(f.gaps, expert_path); !warning.empty()) {
    std::fprintf(stderr, "%s\n", warning.c_str());
  }
  *log += "filled_points " + std::to_string(f.gaps.queries.size()) + "\n";
  return learner::filled_expert(expert, f.gaps, f.points, f.where, o.speed_scale_mps);
}

// The iterations of an adversarial trainer (GAIL, ImIn-GAIL) from where it stands to `o.iterations`: one line per
// iteration (from `describe`), the checkpoint and the log written after each.
template <class Trainer, class Describe>
void iterate_and_checkpoint(Trainer& trainer, const TrainOptions& o, bool resume, std::string& log,
                            const std::string& log_path, const std::string& checkpoint_path, Describe describe) {
  if (resume) {
    kernel::Expected<learner::TrainingCheckpoint> c = learner::load_checkpoint(checkpoint_path);
    if (!c.ok()) throw std::runtime_error(c.error().message);
    if (kernel::Expected<void> restored = trainer.restore(c.value()); !restored.ok()) {
      throw std::runtime_error(restored.error().within(checkpoint_path).message);
    }
    if (!trainer.generator().policy().parameters().allFinite()) {
      throw std::runtime_error(checkpoint_path + ": the policy's weights are not all finite; expected a checkpoint "
                                                 "of a training that had not diverged (--fresh starts over)");
    }
    log = previous_log(log_path, log) + "resumed at iteration " + std::to_string(trainer.generator().iteration()) + "\n";
  }
  const std::uint64_t start = hal::monotonic_ns();
  const int first = static_cast<int>(trainer.generator().iteration()) + 1;
  stop_if_interrupted(kept_checkpoint(checkpoint_path, "iterations", first - 1));
  for (int k = first; k <= o.iterations; ++k) {
    const std::string line = describe(trainer.iterate(), k) + "  " +
                             eta(static_cast<double>(hal::monotonic_ns() - start) * 1e-9, k - first + 1, o.iterations - first + 1);
    require_finite(trainer.generator().policy(), checkpoint_path, "iteration", k);
    log += line + "\n";
    if (kernel::Expected<void> saved = learner::save_checkpoint(checkpoint_path, trainer.checkpoint()); !saved.ok()) {
      throw std::runtime_error(saved.error().message);
    }
    write_or_throw(log_path, log);
    show(line, k == o.iterations);
    if (k < o.iterations) stop_if_interrupted(kept_checkpoint(checkpoint_path, "iterations", k));
  }
}

// An iteration's line: the generator's figures with the discriminator's accuracies after the reward.
std::string generator_line(const learner::IterationReport& g, int k, int iterations, double expert_accuracy,
                           double generated_accuracy) {
  const learner::TrpoReport& u = g.update;
  char line[260];
  std::snprintf(line, sizeof line,
                "iteration %d/%d  return %.3f  reward %.4f  D acc %.2f/%.2f  kl %.4f  gain %.4f  steps %d  entropy %.3f"
                "  value loss %.4f",
                k, iterations, g.mean_return, u.mean_reward, expert_accuracy, generated_accuracy, u.kl,
                u.surrogate_gain, u.line_search_steps, u.entropy, u.value_loss);
  return line;
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto options = std::make_shared<TrainOptions>();
  CLI::App* command = app.add_subcommand("train", "Train a policy (imin-gail, gail, bc, cfm-rs, cfm-ts, two-step variants)");
  command->add_option("--method", options->method, "imin-gail, gail, bc, cfm-rs or cfm-ts")->required();
  command->add_option("--scenario", options->spec.scenario, "The expert's scenario")->required();
  command->add_option("--expert", options->expert, "The expert's folder (sparse.csv, dense.csv)")->required();
  command->add_option("--expert-points", options->expert_points, "sparse (the paper's setting) or dense")
      ->default_str("sparse");
  command->add_option("--seed", options->seed, "Training seed")->default_str("0");
  command->add_option("--scenario-seed", options->spec.seed, "The scenario's seed, as the expert was made")
      ->default_str("0");
  command->add_option("--iterations", options->iterations,
                      "GAIL iterations, BC epochs, CFM-RS draws (default 100) or CFM-TS moves (default 30)")
      ->default_str("100")
      ->check(CLI::Range(1, 1000000));
  command->add_option("--threads", options->threads, "Rollout threads (results are the same for any count)")
      ->default_str("1")->check(CLI::Range(1, 256));
  command->add_option("--rollouts", options->rollouts, "Rollouts per GAIL iteration")->default_str("1")
      ->check(CLI::Range(1, 1024));
  command->add_option("--discriminator-epochs", options->discriminator_epochs,
                      "GAIL: discriminator epochs per iteration (DESIGN.md: 10; 0 freezes it)")
      ->default_str("10")->check(CLI::Range(0, 1000));
  command->add_option("--discriminator-lr", options->discriminator_learning_rate,
                      "GAIL: the discriminator's Adam learning rate (DESIGN.md: 1e-3)")
      ->default_str("0.001")->check(CLI::PositiveNumber);
  command->add_option("--lambda", options->indnet.lambda, "imin-gail: the weight of L_INT in InDNet's loss")
      ->default_str("0.5")->check(CLI::Range(0.0, 1.0));
  command->add_flag("--gap-input", options->indnet.gap_input, "imin-gail: give the interpolator t_e - t_s too");
  command->add_flag("--no-observed-expert", options->no_observed_expert,
                    "imin-gail: keep the observed sparse points out of the expert class (interpolated points only)");
  command->add_option("--observed-share", options->indnet.observed_share,
                      "imin-gail: the share of each expert minibatch taken from the observed points (default: pooled "
                      "with the interpolated ones, in proportion to their counts)")
      ->check(CLI::Range(0.0, 1.0));
  command->add_flag("--stop-discrimination-gradient", options->stop_discrimination_gradient,
                    "imin-gail: L_D does not train the interpolator (the ablation of the paper's joint training)");
  command->add_option("--indnet-epochs", options->indnet.epochs, "imin-gail: InDNet epochs per iteration")
      ->default_str("10")->check(CLI::Range(0, 1000));
  command->add_option("--indnet-lr", options->indnet.adam.learning_rate, "imin-gail: InDNet's Adam learning rate")
      ->default_str("0.0001")->check(CLI::PositiveNumber);
  command->add_option("--two-step", options->two_step,
                      "bc, gail, cfm-rs, cfm-ts: fill the sparse expert's gaps first, by a pretrained interpolator or "
                      "linearly (interpolator or linear)");
  command->add_option("--interpolator", options->interpolator,
                      "--two-step interpolator: use this trained interpolator (.imn) instead of pretraining one; "
                      "imin-gail: start InDNet's interpolator from it");
  command->add_option("--interpolator-epochs", options->interpolator_epochs,
                      "--two-step interpolator: epochs of pretraining on the default-Krauss simulation")
      ->default_str("50")->check(CLI::Range(1, 100000));
  command->add_option("--interpolator-lr", options->interpolator_learning_rate,
                      "--two-step interpolator: the pretraining's Adam learning rate")
      ->default_str("0.001")->check(CLI::PositiveNumber);
  command->add_option("--cameras", options->spec.cameras,
                      "imin-gail: the cameras that observed the expert, for the downsampler (default: the scenario's)");
  command->add_option("--duration", options->spec.duration_s, "Seconds per rollout (default: the expert's span)");
  command->add_option("--cityflow-version", options->spec.cityflow_version, "current or 2019")->default_str("current");
  command->add_flag("--resume", options->resume,
                    "Continue from <out>.ckpt (a rerun of the same command does so by itself; this insists)");
  command->add_flag("--fresh", options->fresh, "Start over even if <out>.ckpt was left by the same command");
  command->add_option("--out", options->out, "The trained .imn model")->required();
  command->callback([options, command] {
    const TrainOptions& o = *options;
    if (o.resume && o.fresh) throw std::runtime_error("--resume and --fresh: expected one of them at most");
    install_interruption_handlers();
    if (o.method != "imin-gail" && o.method != "gail" && o.method != "bc" && o.method != "cfm-rs" && o.method != "cfm-ts") {
      throw std::runtime_error("--method " + o.method + ": expected imin-gail, gail, bc, cfm-rs or cfm-ts");
    }
    if (o.expert_points != "sparse" && o.expert_points != "dense") {
      throw std::runtime_error("--expert-points " + o.expert_points + ": expected sparse or dense");
    }
    if (!o.two_step.empty()) {
      if (o.two_step != "interpolator" && o.two_step != "linear") {
        throw std::runtime_error("--two-step " + o.two_step + ": expected interpolator or linear");
      }
      if (o.method == "imin-gail") {
        throw std::runtime_error("--two-step: imin-gail interpolates as it learns; expected bc, gail, cfm-rs or cfm-ts");
      }
      if (o.expert_points != "sparse") throw std::runtime_error("--two-step: fills a sparse expert; expected --expert-points sparse");
    }
    if (!o.interpolator.empty() && o.two_step != "interpolator" && o.method != "imin-gail") {
      throw std::runtime_error("--interpolator: used by --two-step interpolator and by imin-gail (its starting point) only");
    }
    const std::string expert_path = (std::filesystem::path(o.expert) / (o.expert_points + ".csv")).string();
    // The policy's model: the scenario with the policy driver (the network is given per run).
    RunSpec spec = o.spec;
    spec.driver = "cityflow";
    if (o.method != "imin-gail") spec.cameras = "none";  // ImIn-GAIL's downsampler needs the expert's cameras
    // The model must cover the expert's span (its spawns), then the rows are placed on it.
    if (spec.duration_s <= 0.0) spec.duration_s = std::max(1.0, expert_last_time_s(expert_path) + 1.0);
    kernel::Expected<PreparedRun> prepared = prepare_run(spec);
    if (!prepared.ok()) throw std::runtime_error(prepared.error().message);
    kernel::Expected<learner::ExpertTrajectories> read = read_expert_csv(expert_path, prepared.value().model);
    if (!read.ok()) throw std::runtime_error(read.error().message);
    learner::ExpertTrajectories expert = std::move(read).value();
    kernel::Model model = prepared.value().model;
    model.driver = kernel::DriverKind::policy;
    std::string two_step_log;
    if (!o.two_step.empty()) expert = two_step_expert(o, spec, model, expert, expert_path, &two_step_log);

    const Eigen::MatrixXd observations = expert.observations();
    const std::vector<double> actions = expert.actions(o.speed_scale_mps);
    std::string log = "method " + o.method + "\nscenario " + o.spec.scenario + "\nseed " + std::to_string(o.seed) +
          "\nscenario_seed " + std::to_string(o.spec.seed) +
          "\nexpert " + expert_path + " " + hash_hex(expert_path) + "\nexpert_points " +
          std::to_string(actions.size()) + "\nduration_s " + std::to_string(spec.duration_s) + "\niterations " +
          std::to_string(o.iterations) + "\nrollouts " + std::to_string(o.rollouts) + "\nthreads " +
          std::to_string(o.threads) + "\ncityflow_version " + o.spec.cityflow_version + "\n" + two_step_log;
    if (o.method == "imin-gail") {
      char settings[300];
      std::snprintf(settings, sizeof settings,
                    "cameras %s\nlambda %g\ngap_input %d\nobserved_expert %d\nobserved_share %s\n"
                    "discrimination_into_interpolator %d\nindnet_epochs %d\nindnet_lr %g\n",
                    prepared.value().cameras.c_str(), o.indnet.lambda, o.indnet.gap_input ? 1 : 0,
                    o.no_observed_expert ? 0 : 1,
                    o.indnet.observed_share < 0.0 ? "pooled" : std::to_string(o.indnet.observed_share).c_str(),
                    o.stop_discrimination_gradient ? 0 : 1, o.indnet.epochs, o.indnet.adam.learning_rate);
      log += settings;
    }
    if (o.method == "gail") {
      log += "discriminator_epochs " + std::to_string(o.discriminator_epochs) + "\ndiscriminator_lr " +
             std::to_string(o.discriminator_learning_rate) + "\n";
    }
    const std::string log_path = o.out + ".train.log";
    const std::string checkpoint_path = o.out + ".ckpt";
    const bool resume = continue_from_checkpoint(o, checkpoint_path, log_path, log);
    const std::uint64_t start = hal::monotonic_ns();
    const auto elapsed = [&] { return static_cast<double>(hal::monotonic_ns() - start) * 1e-9; };

    if (o.method == "cfm-rs" || o.method == "cfm-ts") {
      // Calibrate the original Krauss model (the paper's baselines) on the expert's sightings.
      RunSpec krauss_spec = spec;
      krauss_spec.driver = "krauss1998";
      kernel::Expected<PreparedRun> krauss_run = prepare_run(krauss_spec);
      if (!krauss_run.ok()) throw std::runtime_error(krauss_run.error().message);
      // The calibration runs draw their dawdling from the training seed (the spawns stay the scenario seed's), so
      // a search is one stochastic optimisation per seed, not tuned to the noise of the runs it is evaluated on.
      kernel::Model krauss_model = krauss_run.value().model;
      krauss_model.seed = kernel::random::RandomStream(o.seed, 4).next_u64();
      const std::vector<learner::VehicleTrack> sightings = expert.tracks();
      const int budget = command->count("--iterations") > 0 ? o.iterations : (o.method == "cfm-rs" ? 100 : 30);
      const int most = o.method == "cfm-rs" ? budget : 1 + 10 * budget;
      learner::CalibrationLog calibration_log;
      if (resume) {
        kernel::Expected<CalibrationCheckpoint> c = read_calibration_checkpoint(checkpoint_path);
        if (!c.ok()) throw std::runtime_error(c.error().message);
        if (c.value().method != o.method || c.value().seed != o.seed) {
          throw std::runtime_error(checkpoint_path + ": the checkpoint is from --method " + c.value().method +
                                   " --seed " + std::to_string(c.value().seed) + "; expected --method " + o.method +
                                   " --seed " + std::to_string(o.seed));
        }
        calibration_log.known = c.value().evaluated;
        log = previous_log(log_path, log) + "resumed at evaluation " + std::to_string(calibration_log.known.size()) + "\n";
      }
      calibration_log.after_each = [&](const learner::CalibrationResult& so_far) {
        const std::size_t k = so_far.evaluated.size();
        const learner::CalibrationStep& s = so_far.evaluated.back();
        char line[240];
        std::snprintf(line, sizeof line,
                      "evaluation %zu/%d  max speed %.3f m/s  accel %.3f  decel %.3f m/s2  loss %.4f  best %.4f  %s", k,
                      most, s.parameters.max_speed_mps, s.parameters.max_accel_mps2, s.parameters.max_decel_mps2,
                      s.loss, so_far.best.loss, eta(elapsed(), static_cast<int>(k), most).c_str());
        if (k > calibration_log.known.size()) {
          log += std::string(line) + "\n";
          write_or_throw(checkpoint_path, calibration_checkpoint_text({o.method, o.seed, so_far.evaluated}));
          write_or_throw(log_path, log);
        }
        show(line, false);
        if (static_cast<int>(k) < most) stop_if_interrupted(kept_checkpoint(checkpoint_path, "evaluations", k));
      };
      kernel::random::RandomStream random(o.seed, 3);
      const kernel::Expected<learner::CalibrationResult> searched =
          o.method == "cfm-rs"
              ? learner::calibrate_random_search(krauss_model, sightings, budget, random, calibration_log)
              : learner::calibrate_tabu_search(krauss_model, sightings, budget, calibration_log);
      if (!searched.ok()) throw std::runtime_error(searched.error().within(checkpoint_path).message);
      const learner::CalibrationResult& result = searched.value();
      char best[200];
      std::snprintf(best, sizeof best, "best: max speed %.3f m/s, accel %.3f, decel %.3f m/s2, loss %.4f (%zu evaluations, %s)",
                    result.best.parameters.max_speed_mps, result.best.parameters.max_accel_mps2,
                    result.best.parameters.max_decel_mps2, result.best.loss, result.evaluated.size(),
                    eta(elapsed(), 1, 1).c_str());
      log += std::string(best) + "\n";
      show(best, true);
      write_or_throw(o.out, krauss_model_text({"krauss1998", result.best.parameters, result.best.loss}));
      write_or_throw(log_path, log);
      std::printf("wrote %s (%s, %s)\n", o.out.c_str(), checkpoint_path.c_str(), log_path.c_str());
      return;
    }

    if (o.method == "bc") {
      learner::BcTrainer trainer(observations, actions, {}, o.seed);
      if (resume) {
        kernel::Expected<learner::TrainingCheckpoint> c = learner::load_checkpoint(checkpoint_path);
        if (!c.ok()) throw std::runtime_error(c.error().message);
        if (kernel::Expected<void> restored = trainer.restore(c.value()); !restored.ok()) {
          throw std::runtime_error(restored.error().within(checkpoint_path).message);
        }
        log = previous_log(log_path, log) + "resumed at epoch " + std::to_string(trainer.epochs_done()) + "\n";
      }
      stop_if_interrupted(kept_checkpoint(checkpoint_path, "epochs", trainer.epochs_done()));
      for (int k = static_cast<int>(trainer.epochs_done()) + 1; k <= o.iterations; ++k) {
        const double loss = trainer.epoch();
        require_finite(trainer.policy(), checkpoint_path, "epoch", k);
        char line[160];
        std::snprintf(line, sizeof line, "epoch %d/%d  loss %.5f  %s", k, o.iterations, loss,
                      eta(elapsed(), k, o.iterations).c_str());
        log += std::string(line) + "\n";
        if (kernel::Expected<void> saved = learner::save_checkpoint(checkpoint_path, trainer.checkpoint()); !saved.ok()) {
          throw std::runtime_error(saved.error().message);
        }
        write_or_throw(log_path, log);
        show(line, k == o.iterations);
        if (k < o.iterations) stop_if_interrupted(kept_checkpoint(checkpoint_path, "epochs", k));
      }
      write_model(o.out, trainer.policy(), o.speed_scale_mps);
      std::printf("wrote %s (%s, %s)\n", o.out.c_str(), checkpoint_path.c_str(), log_path.c_str());
      return;
    }

    learner::TrainerOptions generator;
    generator.seed = o.seed;
    generator.threads = o.threads;
    generator.rollouts_per_iteration = o.rollouts;
    generator.speed_scale_mps = o.speed_scale_mps;
    if (o.method == "imin-gail") {
      learner::ImInGailOptions imin;
      imin.trainer = generator;
      imin.indnet = o.indnet;
      imin.indnet.observed_expert = !o.no_observed_expert;
      imin.indnet.discrimination_into_interpolator = !o.stop_discrimination_gradient;
      learner::ImInGailTrainer trainer(model, imin, expert);
      if (!o.interpolator.empty()) {
        kernel::Expected<LoadedModelFile> file = load_model_file(o.interpolator);
        if (!file.ok()) throw std::runtime_error(file.error().message);
        if (file.value().model.format != nn::NumberFormat::float32) {
          throw std::runtime_error(o.interpolator + ": an int16 interpolator; expected the float32 model to train on");
        }
        if (kernel::Expected<void> started = trainer.start_from_interpolator(learner::from_float_mlp(file.value().model.mlp_f32()));
            !started.ok()) {
          throw std::runtime_error(started.error().within(o.interpolator).message);
        }
        log += "interpolator_start " + o.interpolator + " " + hash_hex(o.interpolator) + "\n";
      }
      const learner::ExpertGaps& gaps = trainer.expert_gaps();
      char gap_line[240];
      std::snprintf(gap_line, sizeof gap_line, "expert_gaps %zu points to interpolate; %zu of %zu vehicles have no gap\n",
                    gaps.queries.size(), gaps.vehicles_without_gaps, gaps.vehicles);
      log += gap_line;
      if (const std::string warning = vehicles_without_gaps_warning(gaps, expert_path); !warning.empty()) {
        std::fprintf(stderr, "%s (their points still join the expert class)\n", warning.c_str());
      }
      iterate_and_checkpoint(trainer, o, resume, log, log_path, checkpoint_path, [&](const learner::ImInGailReport& r, int k) {
        char tail[320];
        std::snprintf(tail, sizeof tail,
                      "  D on interpolated %.2f observed %.2f  indnet loss %.4f (int %.4f, D %.4f)  interpolation rmse %.4f -> %.4f (speed %.3f m/s, %zu examples)",
                      r.indnet.interpolated_accuracy, r.indnet.observed_accuracy, r.indnet.loss.total, r.indnet.loss.interpolation, r.indnet.loss.discrimination,
                      r.indnet.before.rmse, r.indnet.after.rmse, r.indnet.before.speed_rmse_mps, r.examples);
        return generator_line(r.generator, k, o.iterations, r.indnet.expert_accuracy, r.indnet.generated_accuracy) + tail;
      });
      write_model(o.out, trainer.generator().policy(), o.speed_scale_mps);
      const std::string interpolator_path = interpolator_model_path(o.out);
      write_model(interpolator_path, trainer.indnet().interpolator(), 1.0);
      std::printf("wrote %s and %s (%s, %s)\n", o.out.c_str(), interpolator_path.c_str(), checkpoint_path.c_str(),
                  log_path.c_str());
      return;
    }
    learner::GailOptions gail;
    gail.trainer = generator;
    gail.discriminator_epochs = o.discriminator_epochs;
    gail.discriminator_adam.learning_rate = o.discriminator_learning_rate;
    learner::GailTrainer trainer(model, gail, learner::state_action_inputs(observations, actions));
    iterate_and_checkpoint(trainer, o, resume, log, log_path, checkpoint_path, [&](const learner::GailReport& r, int k) {
      return generator_line(r.generator, k, o.iterations, r.discriminator.expert_accuracy,
                            r.discriminator.generated_accuracy);
    });
    write_model(o.out, trainer.generator().policy(), o.speed_scale_mps);
    std::printf("wrote %s (%s, %s)\n", o.out.c_str(), checkpoint_path.c_str(), log_path.c_str());
  });
}

}  // namespace imin_app
