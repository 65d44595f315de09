#include "commands/run_options.hpp"

#include <CLI/CLI.hpp>

namespace imin_app {

void add_scenario_options(CLI::App& command, RunSpec& spec, ScenarioRole role) {
  if (role == ScenarioRole::simulated) {
    command
        .add_option("--scenario", spec.scenario,
                    "ring, ring:N, intersection, grid:RxC, hangzhou_4x4, la_1x4, hangzhou_1x1, cityflow_example, "
                    "or a CityFlow config.json")
        ->required();
    command.add_option("--seed", spec.seed, "Random seed")->default_str("0");
  } else {
    command.add_option("--scenario", spec.scenario, "The expert's scenario")->required();
    command.add_option("--scenario-seed", spec.seed, "The scenario's seed, as the expert was made")->default_str("0");
  }
  command
      .add_option("--realisation", spec.realisation,
                  role == ScenarioRole::simulated
                      ? "0: the scenario as given; k >= 1: a tuning realisation of the same traffic (flows of one "
                        "departure k x 600 s earlier, periodic flows at seeded phases)"
                      : "The realisation of the scenario the expert was made on (0: the scenario as given)")
      ->default_str("0");
  command.add_flag("--policy-stop-lines", spec.policy_stop_lines,
                   "The policy driver keeps to red and blocked stop lines and yields as every other driver does "
                   "(default: it drives freely, only the collision guard holding it)");
  command.add_flag("--cityflow-cap", spec.cityflow_cap,
                   "The paper's released test: every driver's speed (the policy's, a calibrated Krauss model's) is "
                   "capped by the cityflow driver's (CityFlow's "
                   "next_speed_est under --cityflow-version); not the strict protocol");
  command.add_flag("--policy-teacher-forced", spec.policy_teacher_forced,
                   "The paper's released training: the policy driver executes the cityflow driver's speed and records "
                   "the policy's own action (rollouts are the expert's trajectories); not the strict protocol");
  command
      .add_option("--cityflow-version", spec.cityflow_version,
                  "CityFlow's rules for the cityflow driver and CityFlow scenarios: current (CityFlow 81ee0f4) "
                  "or 2019 (the pre-release build that made the paper's LA and Hangzhou data)")
      ->default_str("current");
}

void add_cameras_option(CLI::App& command, RunSpec& spec, const char* help) {
  command.add_option("--cameras", spec.cameras, help);
}

void add_duration_option(CLI::App& command, RunSpec& spec, const char* help) {
  command.add_option("--duration", spec.duration_s, help)->check(CLI::Range(0.001, 1.0e7));
}

void add_dynamics_option(CLI::App& command, RunSpec& spec) {
  command.add_option("--dynamics", spec.dynamics, "ideal or lagged")->default_str("ideal");
}

}  // namespace imin_app
