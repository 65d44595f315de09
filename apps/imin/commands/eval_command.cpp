#include "commands/eval_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "commands/run_options.hpp"
#include "commands/stop_lines_note.hpp"
#include "formats/expert_csv.hpp"
#include "formats/krauss_model_file.hpp"
#include "formats/trajectory_csv.hpp"
#include "io/atomic_file.hpp"
#include "io/value_or_throw.hpp"
#include "learner/eval/evaluation.hpp"

namespace imin_app {
namespace {

struct EvalOptions {
  RunSpec spec;
  std::string driver;  // instead of a model: the oracle, a driver model of the kernel re-simulated
  std::string expert;
  bool from_first_step = false;  // the expert records each vehicle first after its first step
  std::string tracks;            // where to write the expert's, its sightings' and the generated trajectories
  bool json = false;
};

// The route distance and speed of every point of `expert`, `observed` (its sightings) and `generated`, one CSV
// row each with its source; the case-study figure reads these.
std::string tracks_csv(const std::vector<learner::VehicleTrack>& expert,
                       const std::vector<learner::VehicleTrack>& observed,
                       const std::vector<learner::VehicleTrack>& generated, const kernel::Model& model) {
  std::string out = "source,vehicle_id,t_s,route_m,speed_mps\n";
  char line[160];
  const auto add = [&](const char* source, const std::vector<learner::VehicleTrack>& tracks) {
    for (const learner::VehicleTrack& track : tracks) {
      const std::string id = vehicle_id(model, track.vehicle);
      for (const learner::TrajectorySample& s : track.samples) {
        std::snprintf(line, sizeof line, "%s,%s,%.3f,%.17g,%.17g\n", source, id.c_str(),
                      static_cast<double>(s.time_ms) / 1000.0, s.route_m, s.speed_mps);
        out += line;
      }
    }
  };
  add("expert", expert);
  add("observed", observed);
  add("generated", generated);
  return out;
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* command =
      app.add_subcommand("eval", "Evaluate a model against expert trajectories (RMSE of position, travel time, speed)");
  CLI::Option* model = command->add_option("--model", options->spec.model,
                                           "The policy's .imn model, or a calibrated Krauss model (.json)");
  CLI::Option* driver =
      command->add_option("--driver", options->driver,
                          "Instead of --model: a driver model of the kernel (the oracle: the expert's own model)");
  model->excludes(driver);
  command->add_option("--idm-spread", options->spec.idm_spread,
                      "--driver idm: relative spread of per-vehicle parameters");
  command->add_option("--idm-noise", options->spec.idm_noise_mps2, "--driver idm: acceleration noise, m/s^2");
  command->add_flag("--expert-from-first-step", options->from_first_step,
                    "The expert's dense.csv records each vehicle first after its first step, as the paper's "
                    "environment did (la_1x4); generated trajectories are then read the same way");
  command->add_option("--tracks", options->tracks,
                      "Also write every expert, sighted and generated point's route distance and speed to this CSV");
  add_scenario_options(*command, options->spec, ScenarioRole::expert);
  command->add_option("--expert", options->expert, "The expert's folder (its dense.csv)")->required();
  add_duration_option(*command, options->spec, "Simulated seconds (default: until the expert's last point)");
  command->add_flag("--json", options->json, "Print one JSON object");
  command->callback([options] {
    RunSpec spec = options->spec;
    if (spec.model.empty() && options->driver.empty()) throw std::runtime_error("eval: expected --model or --driver");
    spec.driver = options->driver.empty() ? "policy" : options->driver;
    if (spec.driver == "policy" && spec.model.empty()) {
      throw std::runtime_error("--driver policy: give the policy with --model instead");
    }
    bool krauss = !options->driver.empty();  // a driver model: tracks without a policy
    if (is_krauss_model_file(spec.model)) {  // a calibrated Krauss driver (CFM-RS, CFM-TS)
      spec.driver = value_or_throw(read_krauss_model_file(spec.model)).driver;
      krauss = true;
    }
    if (!krauss) note_if_stop_lines_differ_from_training(spec.model, spec.policy_stop_lines, "eval");
    spec.policy_sample = false;
    spec.cameras = "none";
    const std::string dense = (std::filesystem::path(options->expert) / "dense.csv").string();
    // The expert's span decides the default duration; read it against a first build of the scenario.
    if (spec.duration_s <= 0.0) spec.duration_s = std::max(1.0, expert_last_time_s(dense) + 1.0);
    const PreparedRun run = value_or_throw(prepare_run(spec));
    const learner::ExpertTrajectories expert = value_or_throw(read_expert_csv(dense, run.model));
    // Generated trajectories are read as the expert's dense.csv was recorded (lane points, travel times from them).
    learner::RecordingRule rule;
    rule.from_first_step = options->from_first_step;
    const learner::ExpertComparison c = value_or_throw(
        learner::compare_with_expert(run.model, krauss ? nullptr : &run.policy.network, expert, rule), spec.model);
    const learner::TrajectoryMetrics& m = c.metrics;
    if (!options->tracks.empty()) {
      std::vector<learner::VehicleTrack> observed;
      const std::string sparse = (std::filesystem::path(options->expert) / "sparse.csv").string();
      if (std::filesystem::exists(sparse)) {
        observed = learner::expert_tracks(value_or_throw(read_expert_csv(sparse, run.model)));
      }
      write_file_or_throw(options->tracks, tracks_csv(c.expert, observed, c.generated, run.model));
    }
    if (options->json) {
      const nlohmann::json out = {{"rmse_time_s", m.rmse_time_s},
                                  {"rmse_pos_km", m.rmse_pos_km},
                                  {"rmse_speed_mps", m.rmse_speed_mps},
                                  {"expert_vehicles", m.expert_vehicles},
                                  {"timed_vehicles", m.timed_vehicles},
                                  {"missing_vehicles", m.missing_vehicles},
                                  {"seconds", m.seconds},
                                  {"travel_time", c.first_lap ? "first lap" : "trip"}};
      std::printf("%s\n", out.dump().c_str());
    } else {
      std::printf(
          "rmse_time_s %.6g (%zu vehicles, %s)\nrmse_pos_km %.6g\nrmse_speed_mps %.6g\n"
          "expert vehicles %zu, of them never driven by the model %zu, over %zu s\n",
          m.rmse_time_s, m.timed_vehicles, c.first_lap ? "first lap" : "whole trip", m.rmse_pos_km, m.rmse_speed_mps,
          m.expert_vehicles, m.missing_vehicles, m.seconds);
    }
  });
}

}  // namespace imin_app
