#include "commands/two_step_expert.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>

#include "formats/model_io.hpp"
#include "formats/shortest_decimal.hpp"
#include "io/atomic_file.hpp"
#include "io/value_or_throw.hpp"
#include "learner/data/gap_filling.hpp"
#include "learner/data/interpolator_pretraining.hpp"

namespace imin_app {
namespace {

// InDNet's interpolator pretrained on a krauss1998 simulation of `spec`'s scenario, written beside the output and
// read back, so that a pretrained and a given interpolator fill the gaps alike: as an .imn through nn/.
LoadedModelFile pretrained_interpolator(const TwoStepOptions& o, const RunSpec& spec, learner::TrainLog* log) {
  RunSpec krauss = spec;
  krauss.driver = "krauss1998";
  const PreparedRun run = value_or_throw(prepare_run(krauss));
  learner::InDNetOptions options;
  options.epochs = o.pretraining_epochs;
  options.adam.learning_rate = o.pretraining_learning_rate;
  const learner::PretrainedInterpolator pre =
      learner::pretrain_interpolator(run.model, options, o.seed, o.speed_scale_mps);
  const std::string path = interpolator_model_path(o.out);
  write_file_or_throw(path, model_file_bytes(pre.net.interpolator(), 1.0));
  char line[300];
  std::snprintf(line, sizeof line,
                "interpolator pretrained on krauss1998 (cameras %s): %zu examples, %d epochs, lr %g, rmse %.4f -> %.4f "
                "(speed %.3f -> %.3f m/s), written to %s\n",
                run.cameras.c_str(), pre.examples, o.pretraining_epochs, o.pretraining_learning_rate, pre.before.rmse,
                pre.after.rmse, pre.before.speed_rmse_mps, pre.after.speed_rmse_mps, path.c_str());
  std::fputs(line, stderr);
  char lr[kShortestDecimalMaxChars + 1];
  *write_shortest_decimal(o.pretraining_learning_rate, lr) = '\0';
  log->identity.insert(log->identity.end(), {{"pretraining_cameras", run.cameras},
                                             {"pretraining_epochs", std::to_string(o.pretraining_epochs)},
                                             {"pretraining_lr", lr}});
  log->facts.insert(log->facts.end(), {{"pretraining_examples", std::to_string(pre.examples)},
                                       {"pretraining_rmse_before", std::to_string(pre.before.rmse)},
                                       {"pretraining_rmse_after", std::to_string(pre.after.rmse)}});
  return value_or_throw(load_model_file(path));
}

}  // namespace

void add_two_step_options(CLI::App& command, TwoStepOptions& options, std::string& interpolator) {
  command.add_option("--two-step", options.fill,
                     "Fill the sparse expert's gaps first, by a pretrained interpolator or linearly (interpolator or "
                     "linear; bc, gail, cfm-rs, cfm-ts)");
  command.add_option("--interpolator", interpolator,
                     "--two-step interpolator: use this trained interpolator (.imn) instead of pretraining one; "
                     "imin-gail: start InDNet's interpolator from it");
  command
      .add_option("--interpolator-epochs", options.pretraining_epochs,
                  "--two-step interpolator: epochs of pretraining on the default-Krauss simulation")
      ->default_str("50")
      ->check(CLI::Range(1, 100000));
  command
      .add_option("--interpolator-lr", options.pretraining_learning_rate,
                  "--two-step interpolator: the pretraining's Adam learning rate")
      ->default_str("0.001")
      ->check(CLI::PositiveNumber);
}

learner::ExpertTrajectories two_step_expert(const TwoStepOptions& o, const RunSpec& spec, std::int64_t interval_ms,
                                            const learner::ExpertTrajectories& sparse, const std::string& expert_path,
                                            learner::TrainLog* log) {
  log->identity.emplace_back("two_step", o.fill);
  const bool indnet = o.fill == "interpolator";
  LoadedModelFile file;
  if (indnet && !o.interpolator.empty()) {
    file = value_or_throw(load_model_file(o.interpolator));
    log->identity.emplace_back("interpolator", o.interpolator + " " + input_hash_hex(o.interpolator));
  } else if (indnet) {
    file = pretrained_interpolator(o, spec, log);
  }
  const learner::FilledGaps f =
      value_or_throw(learner::fill_expert_gaps(indnet ? "indnet" : "linear", sparse, interval_ms,
                                               indnet ? &file.model : nullptr, o.interpolator, o.speed_scale_mps));
  if (const std::string warning = learner::vehicles_without_gaps_warning(f.gaps); !warning.empty()) {
    std::fprintf(stderr, "warning: %s: %s\n", expert_path.c_str(), warning.c_str());
  }
  log->identity.emplace_back("filled_points", std::to_string(f.gaps.queries.size()));
  return learner::filled_expert(sparse, f.gaps, f.points, f.where, o.speed_scale_mps);
}

}  // namespace imin_app
