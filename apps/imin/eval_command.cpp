#include "eval_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "expert_csv.hpp"
#include "krauss_model_file.hpp"
#include "learner/evaluation.hpp"
#include "run_spec.hpp"

namespace imin_app {
namespace {

struct EvalOptions {
  RunSpec spec;
  std::string expert;
  bool json = false;
};

// The lap of a looping path (a ring), 0 for a network vehicles leave.
double lap_length_m(const kernel::Model& model) {
  if (model.paths.empty() || !model.paths.front().loops) return 0.0;
  const kernel::Path& path = model.paths.front();
  const std::uint32_t last = path.first + path.count - 1;
  return model.path_start_m[last] + model.drivables[model.path_drivables[last]].length_m;
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* command =
      app.add_subcommand("eval", "Evaluate a model against expert trajectories (RMSE of position, travel time, speed)");
  command->add_option("--model", options->spec.model, "The policy's .imn model")->required();
  command->add_option("--scenario", options->spec.scenario, "The expert's scenario")->required();
  command->add_option("--expert", options->expert, "The expert's folder (its dense.csv)")->required();
  command->add_option("--duration", options->spec.duration_s,
                      "Simulated seconds (default: until the expert's last point)");
  command->add_option("--scenario-seed", options->spec.seed, "The scenario's seed, as the expert was made")
      ->default_str("0");
  command->add_option("--cityflow-version", options->spec.cityflow_version, "current or 2019")->default_str("current");
  command->add_flag("--json", options->json, "Print one JSON object");
  command->callback([options] {
    RunSpec spec = options->spec;
    spec.driver = "policy";
    bool krauss = false;
    if (is_krauss_model_file(spec.model)) {  // a calibrated Krauss driver (CFM-RS, CFM-TS)
      kernel::Expected<KraussModelFile> file = read_krauss_model_file(spec.model);
      if (!file.ok()) throw std::runtime_error(file.error().message);
      spec.driver = file.value().driver;
      krauss = true;
    }
    spec.policy_sample = false;
    spec.cameras = "none";
    const std::string dense = (std::filesystem::path(options->expert) / "dense.csv").string();
    // The expert's span decides the default duration; read it against a first build of the scenario.
    if (spec.duration_s <= 0.0) spec.duration_s = std::max(1.0, expert_last_time_s(dense) + 1.0);
    kernel::Expected<PreparedRun> prepared = prepare_run(spec);
    if (!prepared.ok()) throw std::runtime_error(prepared.error().message);
    const PreparedRun& run = prepared.value();
    kernel::Expected<learner::ExpertTrajectories> expert = read_expert_csv(dense, run.model);
    if (!expert.ok()) throw std::runtime_error(expert.error().message);
    const double lap = lap_length_m(run.model);
    std::int64_t end_ms = 0;
    std::vector<learner::VehicleTrack> generated = krauss ? learner::driver_tracks(run.model, &end_ms)
                                                          : learner::policy_tracks(run.model, run.policy.network, &end_ms);
    std::vector<learner::VehicleTrack> reference = learner::expert_tracks(expert.value());
    if (lap > 0.0) {
      learner::use_first_lap_times(generated, lap);
      learner::use_first_lap_times(reference, lap);
    }
    const learner::TrajectoryMetrics m = learner::compare_trajectories(reference, generated, end_ms);
    if (options->json) {
      const nlohmann::json out = {{"rmse_time_s", m.rmse_time_s},         {"rmse_pos_km", m.rmse_pos_km},
                                  {"rmse_speed_mps", m.rmse_speed_mps},   {"expert_vehicles", m.expert_vehicles},
                                  {"timed_vehicles", m.timed_vehicles},   {"missing_vehicles", m.missing_vehicles},
                                  {"seconds", m.seconds},                 {"travel_time", lap > 0.0 ? "first lap" : "trip"}};
      std::printf("%s\n", out.dump().c_str());
    } else {
      std::printf("rmse_time_s %.6g (%zu vehicles, %s)\nrmse_pos_km %.6g\nrmse_speed_mps %.6g\n"
                  "expert vehicles %zu, of them never driven by the model %zu, over %zu s\n",
                  m.rmse_time_s, m.timed_vehicles, lap > 0.0 ? "first lap" : "whole trip", m.rmse_pos_km,
                  m.rmse_speed_mps, m.expert_vehicles, m.missing_vehicles, m.seconds);
    }
  });
}

}  // namespace imin_app
