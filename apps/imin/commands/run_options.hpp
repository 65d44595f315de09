// The options that say which run a command is about — the scenario, its seed, CityFlow's rules, the cameras, the
// duration and the dynamics — declared once here and shared by every command, so that they read the same
// everywhere. `imin simulate` runs the scenario itself and takes its seed as --seed; train, eval and interpolate
// work on an expert made on a scenario and take that run's seed as --scenario-seed (their --seed, where they have
// one, is the training seed).
#pragma once

#include "formats/run_spec.hpp"

namespace CLI {
class App;
}

namespace imin_app {

// Whose scenario the options describe.
enum class ScenarioRole {
  simulated,  // imin simulate: the run itself
  expert,     // train, eval, interpolate: the run that made the expert
};

// --scenario (required), the scenario's seed (--seed or --scenario-seed by `role`) and --cityflow-version.
void add_scenario_options(CLI::App& command, RunSpec& spec, ScenarioRole role);

// --cameras, with `help` saying what they are for in this command.
void add_cameras_option(CLI::App& command, RunSpec& spec, const char* help);

// --duration, with `help` saying its default in this command.
void add_duration_option(CLI::App& command, RunSpec& spec, const char* help);

// --dynamics (ideal or lagged).
void add_dynamics_option(CLI::App& command, RunSpec& spec);

}  // namespace imin_app
