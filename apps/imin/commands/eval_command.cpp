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
#include "learner/eval/released_metrics.hpp"
#include "learner/nets/float_mlp.hpp"

namespace imin_app {
namespace {

struct EvalOptions {
  RunSpec spec;
  std::string driver;  // instead of a model: the oracle, a driver model of the kernel re-simulated
  std::string expert;
  bool from_first_step = false;  // the expert records each vehicle first after its first step
  std::string tracks;            // where to write the expert's, its sightings' and the generated trajectories
  bool json = false;
  // The paper's released protocol (issue 28), a preset of the four elements below it; each may be given alone.
  std::string protocol = "strict";
  std::string metrics;              // strict (DESIGN.md section 6) or released (learner/eval/released_metrics.hpp)
  std::string action;               // mean or sample: how the policy picks its action
  std::uint64_t sample_seed = 500;  // the released test's torch seed
  std::int64_t episode_s = 500;     // the released metrics' max_episode_len
  std::string road_length_unit = "km";
  bool top_speed = false;  // the sanity policy learner::top_speed_mlp instead of a model
};

// The strict metrics as eval prints them in JSON.
nlohmann::json strict_json(const learner::ExpertComparison& c) {
  const learner::TrajectoryMetrics& m = c.metrics;
  return {{"rmse_time_s", m.rmse_time_s},
          {"rmse_pos_km", m.rmse_pos_km},
          {"rmse_speed_mps", m.rmse_speed_mps},
          {"expert_vehicles", m.expert_vehicles},
          {"timed_vehicles", m.timed_vehicles},
          {"missing_vehicles", m.missing_vehicles},
          {"seconds", m.seconds},
          {"travel_time", c.first_lap ? "first lap" : "trip"}};
}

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
  CLI::Option* top = command->add_flag(
      "--top-speed", options->top_speed,
      "Instead of --model: a policy asking for its full speed scale (20 m/s) everywhere, the paper's protocol's "
      "sanity row (under --cityflow-cap it drives as CityFlow's own model)");
  top->excludes(model)->excludes(driver);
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
  command
      ->add_option("--protocol", options->protocol,
                   "strict (DESIGN.md's) or paper: the paper's released test, i.e. --cityflow-cap, --action sample "
                   "and --metrics released together (docs/RESULTS.md)")
      ->check(CLI::IsMember({"strict", "paper"}))
      ->default_str("strict");
  command
      ->add_option("--metrics", options->metrics,
                   "strict (DESIGN.md section 6) or released (the paper's released code: RMSE_pos over every second "
                   "of --episode, RMSE_time per vehicle and lane, and per vehicle on the released sparse rows)")
      ->check(CLI::IsMember({"strict", "released"}));
  command->add_option("--action", options->action, "mean or sample: the policy's Beta mean or a draw of --sample-seed")
      ->check(CLI::IsMember({"mean", "sample"}));
  command->add_option("--sample-seed", options->sample_seed, "--action sample: the draws' seed")->default_str("500");
  command
      ->add_option("--episode", options->episode_s,
                   "--metrics released: the seconds RMSE_pos averages over (max_episode_len; the run lasts at least "
                   "this long)")
      ->check(CLI::Range(1, 1000000))
      ->default_str("500");
  command
      ->add_option("--road-length-unit", options->road_length_unit,
                   "--metrics released: km, or m as LA's roadnet_len.json has it (the released code adds metres to km)")
      ->check(CLI::IsMember({"km", "m"}))
      ->default_str("km");
  command->callback([options] {
    RunSpec spec = options->spec;
    if (spec.model.empty() && options->driver.empty() && !options->top_speed) {
      throw std::runtime_error("eval: expected --model, --driver or --top-speed");
    }
    spec.driver = options->driver.empty() ? "policy" : options->driver;
    if (options->top_speed) spec.driver = "cityflow";  // the scenario's build; the policy driver is set below
    if (spec.driver == "policy" && spec.model.empty()) {
      throw std::runtime_error("--driver policy: give the policy with --model instead");
    }
    bool krauss = !options->driver.empty();  // a driver model: tracks without a policy
    if (is_krauss_model_file(spec.model)) {  // a calibrated Krauss driver (CFM-RS, CFM-TS)
      spec.driver = value_or_throw(read_krauss_model_file(spec.model)).driver;
      krauss = true;
    }
    if (options->top_speed) krauss = false;
    if (!krauss && !options->top_speed)
      note_if_stop_lines_differ_from_training(spec.model, spec.policy_stop_lines, "eval");
    const bool paper = options->protocol == "paper";
    const std::string metrics = !options->metrics.empty() ? options->metrics : paper ? "released" : "strict";
    const std::string action = !options->action.empty() ? options->action : paper ? "sample" : "mean";
    if (paper) spec.cityflow_cap = true;
    spec.policy_sample = false;
    spec.cameras = "none";
    const std::string dense = (std::filesystem::path(options->expert) / "dense.csv").string();
    // The expert's span decides the default duration; read it against a first build of the scenario. The released
    // test runs its whole episode.
    const double expert_span_s = std::max(1.0, expert_last_time_s(dense) + 1.0);
    if (spec.duration_s <= 0.0) {
      spec.duration_s = expert_span_s;
      if (metrics == "released") spec.duration_s = std::max(spec.duration_s, static_cast<double>(options->episode_s));
    }
    PreparedRun run = value_or_throw(prepare_run(spec));
    const learner::FloatMlp top_speed = learner::top_speed_mlp();
    if (options->top_speed) {
      run.model.driver = kernel::DriverKind::policy;
      run.policy.network = learner::float_model(top_speed, 20.0f);
    }
    const learner::ExpertTrajectories expert = value_or_throw(read_expert_csv(dense, run.model));
    // Generated trajectories are read as the expert's dense.csv was recorded (lane points, travel times from them).
    learner::RecordingRule rule;
    rule.from_first_step = options->from_first_step;
    const learner::PolicyAction policy_action{action == "sample", options->sample_seed};
    const learner::ExpertComparison c = value_or_throw(
        learner::compare_with_expert(run.model, krauss ? nullptr : &run.policy.network, expert, rule, policy_action),
        spec.model);
    const learner::TrajectoryMetrics& m = c.metrics;
    if (!options->tracks.empty()) {
      std::vector<learner::VehicleTrack> observed;
      const std::string sparse = (std::filesystem::path(options->expert) / "sparse.csv").string();
      if (std::filesystem::exists(sparse)) {
        observed = learner::expert_tracks(value_or_throw(read_expert_csv(sparse, run.model)));
      }
      write_file_or_throw(options->tracks, tracks_csv(c.expert, observed, c.generated, run.model));
    }
    if (metrics == "released") {
      learner::ReleasedMetricOptions released;
      released.episode_s = options->episode_s;
      released.interval_ms = run.model.interval_ms;
      released.units.road_length_per_m = options->road_length_unit == "m" ? 1.0 : 1e-3;
      const std::vector<double> lanes = learner::road_lengths_m(run.model);
      const learner::ReleasedMetrics r = learner::released_metrics(c.expert, c.generated, lanes, released);
      // Beside them: RMSE_pos with road lengths in metres (LA's roadnet_len.json, as released), and the released
      // metrics over the expert's own span, from the run cut there (the same as a run of that length: the first
      // seconds of a run do not depend on its end).
      learner::ReleasedMetricOptions in_metres = released;
      in_metres.units.road_length_per_m = 1.0;
      const double metres = learner::released_metrics(c.expert, c.generated, lanes, in_metres).rmse_pos;
      learner::ReleasedMetricOptions span = released;
      span.episode_s = static_cast<std::int64_t>(expert_span_s);
      std::vector<learner::VehicleTrack> cut = c.generated;
      for (learner::VehicleTrack& t : cut) {
        std::erase_if(t.samples,
                      [&](const learner::TrajectorySample& s) { return s.time_ms >= span.episode_s * 1000; });
      }
      const learner::ReleasedMetrics within = learner::released_metrics(c.expert, cut, lanes, span);
      // The same names as the strict metrics for the tables (RMSE_time: the dense one, per vehicle and lane), the
      // run's protocol beside them, and the strict metrics of the same run.
      const nlohmann::json out = {{"protocol", options->protocol},
                                  {"metrics", metrics},
                                  {"action", krauss ? "driver" : action},
                                  {"cityflow_cap", spec.cityflow_cap},
                                  {"episode_s", options->episode_s},
                                  {"road_length_unit", options->road_length_unit},
                                  {"rmse_time_s", r.rmse_time_dense_s},
                                  {"rmse_pos_km", r.rmse_pos},
                                  {"rmse_speed_mps", r.rmse_speed_mps},
                                  {"rmse_time_sparse_s", r.rmse_time_sparse_s},
                                  {"rmse_pos_sparse_km", r.rmse_pos_sparse},
                                  {"expert_vehicles", r.expert_vehicles},
                                  {"lane_groups", r.lane_groups},
                                  {"rmse_pos_roads_in_m", metres},
                                  {"span_s", span.episode_s},
                                  {"span",
                                   {{"rmse_pos_km", within.rmse_pos},
                                    {"rmse_time_s", within.rmse_time_dense_s},
                                    {"rmse_time_sparse_s", within.rmse_time_sparse_s}}},
                                  {"strict", strict_json(c)}};
      if (options->json) {
        std::printf("%s\n", out.dump().c_str());
      } else {
        std::printf(
            "released metrics (%s protocol), over %lld s:\nrmse_pos %.6g (%s road lengths)\nrmse_time_s %.6g per "
            "vehicle and lane (%zu groups), %.6g per vehicle on sparse rows\nrmse_speed_mps %.6g\n",
            options->protocol.c_str(), static_cast<long long>(options->episode_s), r.rmse_pos,
            options->road_length_unit.c_str(), r.rmse_time_dense_s, r.lane_groups, r.rmse_time_sparse_s,
            r.rmse_speed_mps);
      }
      return;
    }
    if (options->json) {
      nlohmann::json out = strict_json(c);
      if (options->protocol != "strict" || spec.cityflow_cap || action != "mean") {
        out["protocol"] = options->protocol;
        out["metrics"] = metrics;
        out["action"] = krauss ? "driver" : action;
        out["cityflow_cap"] = spec.cityflow_cap;
      }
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
