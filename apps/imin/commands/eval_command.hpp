// `imin eval`: a policy model (or a calibrated Krauss parameter file) drives every vehicle of a scenario with the
// expert's spawns (the Beta mean), and its trajectories are compared with the expert's dense.csv: RMSE of travel time
// (s; the first lap on a ring), of position (km) and of speed (m/s), with the vehicle counts they cover.
#pragma once

namespace CLI {
class App;
}

namespace imin_app {

// Adds the `eval` subcommand to `app`.
void add_eval_command(CLI::App& app);

}  // namespace imin_app
