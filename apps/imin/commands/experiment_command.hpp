// `imin experiment`: regenerates the paper's tables and figures (DESIGN.md section 6) in one folder: the expert
// folders, one folder per run of the grid (its training and evaluation output and result.json), and the tables
// (table1-3, sparsity, timing: .json, .csv, .md) and figures (case_study, sparsity: .png, .svg). Runs execute as
// child processes, `--jobs` at a time, each depending only on its own inputs; a run whose result.json is there
// (made by the same commands) is kept, so rerunning the command after an interruption redoes only the rest.
#pragma once

namespace CLI {
class App;
}

namespace imin_app {

// Adds the `experiment` subcommand to `app`.
void add_experiment_command(CLI::App& app);

}  // namespace imin_app
