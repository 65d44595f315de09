#include "eval_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "expert_csv.hpp"
#include "hal/file.hpp"
#include "kernel/simulator.hpp"
#include "trajectory_csv.hpp"
#include "krauss_model_file.hpp"
#include "learner/eval/evaluation.hpp"
#include "run_spec.hpp"

namespace imin_app {
namespace {

struct EvalOptions {
  RunSpec spec;
  std::string driver;  // instead of a model: the oracle, a driver model of the kernel re-simulated
  std::string expert;
  bool from_first_step = false;  // the expert records each vehicle first after its first step
  std::string tracks;  // where to write the expert's, its sightings' and the generated trajectories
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
  CLI::Option* model = command->add_option("--model", options->spec.model,
                                           "The policy's .imn model, or a calibrated Krauss model (.json)");
  CLI::Option* driver =
      command->add_option("--driver", options->driver,
                          "Instead of --model: a driver model of the kernel (the oracle: the expert's own model)");
  model->excludes(driver);
  command->add_option("--idm-spread", options->spec.idm_spread, "--driver idm: relative spread of per-vehicle parameters");
  command->add_option("--idm-noise", options->spec.idm_noise_mps2, "--driver idm: acceleration noise, m/s^2");
  command->add_flag("--expert-from-first-step", options->from_first_step,
                    "The expert's dense.csv records each vehicle first after its first step, as the paper's "
                    "environment did (la_1x4); generated trajectories are then read the same way");
  command->add_option("--tracks", options->tracks,
                      "Also write every expert, sighted and generated point's route distance and speed to this CSV");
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
    if (spec.model.empty() && options->driver.empty()) throw std::runtime_error("eval: expected --model or --driver");
    spec.driver = options->driver.empty() ? "policy" : options->driver;
    if (spec.driver == "policy" && spec.model.empty()) {
      throw std::runtime_error("--driver policy: give the policy with --model instead");
    }
    bool krauss = !options->driver.empty();  // a driver model: tracks without a policy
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
    // Generated trajectories are read as the expert's dense.csv was recorded (lane points, travel times from them).
    learner::RecordingRule rule;
    rule.from_first_step = options->from_first_step;
    kernel::StateCounters counters;
    std::vector<learner::VehicleTrack> generated =
        learner::recorded_tracks(run.model, krauss ? nullptr : &run.policy.network, rule, &end_ms, &counters);
    if (kernel::Expected<void> finite = kernel::check_finite_speeds(run.model, counters); !finite.ok()) {
      throw std::runtime_error(spec.model + ": " + finite.error().message);
    }
    std::vector<learner::VehicleTrack> reference = learner::expert_tracks(expert.value());
    if (lap > 0.0) {
      learner::use_first_lap_times(generated, lap);
      learner::use_first_lap_times(reference, lap);
    }
    const learner::TrajectoryMetrics m = learner::compare_trajectories(reference, generated, end_ms);
    if (!options->tracks.empty()) {
      std::vector<learner::VehicleTrack> observed;
      const std::string sparse = (std::filesystem::path(options->expert) / "sparse.csv").string();
      if (std::filesystem::exists(sparse)) {
        kernel::Expected<learner::ExpertTrajectories> sighted = read_expert_csv(sparse, run.model);
        if (!sighted.ok()) throw std::runtime_error(sighted.error().message);
        observed = learner::expert_tracks(sighted.value());
      }
      const std::string csv = tracks_csv(reference, observed, generated, run.model);
      const hal::FileResult written = hal::write_file_atomically(options->tracks.c_str(), csv.data(), csv.size());
      if (!written.ok) throw std::runtime_error(options->tracks + ": cannot write: " + written.reason);
    }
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
