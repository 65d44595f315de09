// Built-in scenarios, generated rather than read: `ring` (the paper's Sugiyama ring), `intersection` (one
// signalised four-way crossing) and `grid:RxC` (a synthetic grid for scaling). Each comes out as a ScenarioSpec,
// the same form a CityFlow config loads into, so the model builder treats all scenarios alike.
#pragma once

#include <string>

#include "kernel/spec/scenario_spec.hpp"
#include "kernel/expected.hpp"

namespace kernel {

// Whether `name` names a built-in scenario (with or without parameters), e.g. `ring`, `ring:100`, `grid:4x4`.
bool is_builtin_scenario(const std::string& name);

// The built-in scenario `name`:
// - `ring[:N]`: one lane closed on itself, 230 m for the paper's 22 vehicles (N vehicles: 230 * N / 22 m, the same
//   density), vehicles evenly spaced and at rest, IDM parameters of the paper (a 2.6, b 4.5, T 1, s0 0, v0 30);
// - `intersection`: four approaches of three 300 m lanes (left, straight, right), one fixed-time signal, a flow on
//   every lane: 300 veh/h on the West and East approaches and 90 veh/h on the South and North ones;
// - `grid:RxC`: R x C signalised crossings 300 m apart, three lanes per approach, four-phase signals, a straight
//   flow of 600 veh/h entering on every boundary road.
// The error names the scenario and what was expected.
Expected<spec::ScenarioSpec> builtin_scenario(const std::string& name);

}  // namespace kernel
