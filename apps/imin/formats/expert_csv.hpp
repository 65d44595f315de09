// Reading expert trajectories from a trajectory CSV (the schema of trajectory_csv.hpp, as `imin simulate` writes it
// and as the paper's data has it) onto a scenario's Model: each row becomes a learner::ExpertPoint on its
// vehicle's route. Refused, with one line naming the file, row and column: a wrong header, a row with another
// number of cells, a non-numeric or non-finite cell, an interval other than the scenario's, a vehicle the scenario
// never spawns, a lane the scenario does not have or that is not on the vehicle's route, time that does not move
// forward within a vehicle, and a file without rows.
#pragma once

#include <string>

#include "kernel/expected.hpp"
#include "kernel/model.hpp"
#include "learner/data/expert_data.hpp"

namespace imin_app {

// The points of the CSV file at `path`, placed on `model`'s routes.
kernel::Expected<learner::ExpertTrajectories> read_expert_csv(const std::string& path, const kernel::Model& model);

// The last time in the t_s column of the CSV at `path`, seconds (0 when it has no readable row): the span a model
// must cover before the file can be placed on it. Malformed rows are skipped here; read_expert_csv names them.
double expert_last_time_s(const std::string& path);

// The same from the file's text (`path` names it in errors).
kernel::Expected<learner::ExpertTrajectories> parse_expert_csv(const std::string& text, const std::string& path,
                                                               const kernel::Model& model);

}  // namespace imin_app
