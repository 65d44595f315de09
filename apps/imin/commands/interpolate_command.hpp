// `imin interpolate`: fills the gaps between an expert's sightings (its sparse.csv) by linear, PCHIP or Kalman
// interpolation of position or by a trained InDNet interpolator, writes the recovered dense trajectories (observed and
// filled points) and, when the expert folder has a dense.csv, their RMSE of position and speed against it at the
// filled points.
#pragma once

namespace CLI {
class App;
}

namespace imin_app {

// Registers the subcommand.
void add_interpolate_command(CLI::App& app);

}  // namespace imin_app
