// The grid of `imin experiment` (DESIGN.md section 6): the paper's four datasets, how each expert is made, and
// every run of Table 2 (five methods and the oracle on each dataset), Table 3 (the two-step variants on Ring and
// Intersection) and the sparsity study (ImIn-GAIL at sampling rates 2-100 %), each run a training command and an
// evaluation command of this program, so that a run's result depends on its own inputs only.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "learner/methods/method_kind.hpp"

namespace imin_app::experiment {

// A cell of the paper's tables: RMSE of travel time (s) and of position (km).
struct PaperCell {
  double time_s = 0.0;
  double pos_km = 0.0;
};

// One of the paper's datasets and how its expert is made.
struct Dataset {
  std::string name;                      // ring, intersection, la_1x4, hangzhou_4x4
  std::string scenario;                  // --scenario
  std::uint64_t scenario_seed = 0;       // --scenario-seed, as the expert was simulated
  std::string cityflow_version;          // current or 2019 (the paper's CityFlow, for LA and Hangzhou)
  double duration_s = 300.0;             // the expert's simulated seconds
  std::vector<std::string> driver_args;  // the expert's driver (and the oracle's): --driver ... and its options
  std::string paper_dense;               // la_1x4: the paper's dense.csv (in the data folder), evaluated against as is
  std::string paper_sparse;              // la_1x4, hangzhou_4x4: the paper's sparse.csv, whose points are trained on
  bool from_first_step = false;          // the expert's dense.csv records a vehicle first after its first step
  std::string title;                     // in the tables and figures: "LA 1x4"
  double points_per_rollout = 0.0;       // the expert's points per rollout, for the runs' cost guess
  // The paper's Table 1 figures for the dataset, and its Table 2 and Table 3 cells by row (a method's name, or
  // "<method>-two-step-interpolator"); a row the paper does not have has no cell.
  std::size_t paper_vehicles = 0, paper_dense_points = 0, paper_sparse_points = 0;
  std::map<std::string, PaperCell> paper_table2, paper_table3;
  // The settings chosen for a method on this dataset's tuning realisation (issue 27, docs/LEARNER.md), as flags of
  // `imin train`, beyond the method table's defaults: given to every run of the method on the dataset but its
  // DESIGN-settings row.
  std::map<std::string, std::vector<std::string>> tuned_flags;
  // The strict protocol's traffic rule for the policy (issue 27, a departure from DESIGN.md section 6, which holds
  // the policy by the collision guard only): in training and evaluation alike the policy driver keeps to red and
  // blocked stop lines as the expert's `cityflow` driver and CFM's Krauss do (`--policy-stop-lines`).
  bool policy_stop_lines = true;
  // The budget chosen for a method on this dataset's tuning realisation (its iterations, epochs, draws or moves;
  // issue 27's amended protocol), in place of Budget's; not for its DESIGN-settings row.
  std::map<std::string, int> tuned_iterations;
  // The paper's protocol (issue 28): the episode its released test runs and averages RMSE_pos over
  // (max_episode_len: 500 s by default in runexp_gail.sh, 300 s in the LA scripts).
  std::int64_t released_episode_s = 500;
};

// The four datasets, in the paper's order; nullptr for an unknown name.
const Dataset* find_dataset(const std::string& name);
const std::vector<Dataset>& datasets();

// The variant of a method's row with DESIGN.md's settings (the paper's for ImIn-GAIL), where issue 27's tuning
// moved its defaults away from them: Table 2's row "<method>-design-settings".
inline constexpr const char* kDesignSettings = "design-settings";

// The table of the paper's protocol (issue 28), and its sanity row: a policy asking for top speed everywhere, which
// the test cap turns into CityFlow's own model.
inline constexpr const char* kPaperTable = "paper";
inline constexpr const char* kTopSpeed = "top-speed";

// The rows of Table 2: the methods of `table`, in its order, each followed by its DESIGN-settings row when its
// defaults or a dataset's tuned flags differ from DESIGN.md, then the oracle (the expert's own model re-simulated).
std::vector<std::string> table2_methods(const learner::MethodTable& table = learner::builtin_methods());

// The methods of the paper's Table 3, each in both two-step variants.
const std::vector<std::string>& table3_methods();

// Budgets: the iterations of each method's training.
struct Budget {
  int gail_iterations = 50;        // GAIL and ImIn-GAIL: TRPO iterations of 1 rollout
  int large_gail_iterations = 50;  // the same on hangzhou_4x4 (88,164 points per rollout)
  int bc_epochs = 50;
  int cfm_draws = 100;           // CFM-RS random draws (the paper's 100)
  int cfm_moves = 30;            // CFM-TS tabu moves (the paper's 30)
  int interpolator_epochs = 50;  // two-step: pretraining epochs of the interpolator
  int paper_iterations = 30;     // the paper's protocol: GAIL and ImIn-GAIL episodes (the released max_iter_num)
  // Budgets given on the command line: the datasets' tuned counts do not replace these.
  std::set<learner::ExperimentBudget> given;
  bool large_given = false;  // --large-iterations: hangzhou_4x4's adversarial budget was given
  // The iterations of a run of `kind` on `dataset`: the dataset's tuned count unless `design` (a DESIGN-settings
  // row) or the budget was given, else the budget's.
  int iterations(const learner::MethodKind& kind, const Dataset& dataset, bool design = false) const;
};

// What to run.
struct PlanOptions {
  std::vector<std::string> scenarios;           // Table 2's datasets
  std::vector<std::string> methods;             // Table 2's methods (oracle included or not)
  std::vector<std::string> two_step_scenarios;  // Table 3's datasets (of the paper: ring, intersection)
  std::vector<std::string> sparsity_scenarios;  // the sparsity study's datasets
  std::vector<int> sparsity_rates_percent;      // 2, 20, 40, 60, 80, 100
  int seeds = 5;                                // training seeds 1..seeds
  int sparsity_seeds = 5;                       // the sparsity study's seeds 1..sparsity_seeds
  int design_seeds = 5;                         // the DESIGN-settings rows' seeds 1..design_seeds
  bool strict = true;                           // Table 2, Table 3 and the sparsity study (DESIGN.md's protocol)
  bool paper = false;                           // Table 2 under the paper's released protocol (issue 28)
  Budget budget;
  std::string case_study_scenario = "ring";                         // the case-study figure's dataset (its seed-1 runs)
  const learner::MethodTable* table = &learner::builtin_methods();  // the methods runs are made of
};

// An expert folder of the experiment: a dataset, observed by its own cameras or at a sampling rate.
struct ExpertSpec {
  const Dataset* dataset = nullptr;
  int rate_percent = 0;         // 0: the dataset's cameras; else every dense point kept with this probability
  std::string folder() const;   // relative to the experiment's folder
  std::string cameras() const;  // the cameras the expert was seen by (for --cameras), "" default
};

// One run of the grid.
struct Run {
  std::string table;  // table2, table3, sparsity
  ExpertSpec expert;
  std::string method;                         // a method of the kind table, or oracle
  const learner::MethodKind* kind = nullptr;  // the method's row (null for the oracle)
  std::string variant;                        // "", two-step-interpolator, two-step-linear, design-settings
  int seed = 1;
  bool tracks = false;             // the evaluation also writes tracks.csv (the case-study figure)
  std::string key() const;         // unique, also the run's folder name under runs/
  std::string model_file() const;  // the trained model's file name inside the run's folder
  double expected_cost() const;    // a rough relative cost, to start the longest runs first
};

// Whether a run of `kind` on `dataset` trains with other settings than DESIGN.md's under `budget` (the method
// table's defaults, the dataset's chosen flags, or a chosen count the budget does not fix): where its DESIGN row
// is a row of its own.
bool departs_from_design(const learner::MethodKind& kind, const Dataset& dataset, const Budget& budget);

// The runs of the plan, in a fixed order (tables, datasets, methods, seeds). A DESIGN-settings row is left out on a
// dataset where its method trains with DESIGN.md's settings anyway (its runs would repeat the method's own row).
std::vector<Run> plan_runs(const PlanOptions& options);

// The experts the runs need, each once.
std::vector<ExpertSpec> plan_experts(const std::vector<Run>& runs);

// The training command of `run` (arguments after the program name; empty for the oracle), its files relative to
// `run_folder`, the expert's folder relative to the experiment's.
std::vector<std::string> train_arguments(const Run& run, const Budget& budget, const std::string& run_folder,
                                         const std::string& expert_folder);
// The settings a run of `kind` on `dataset` trains with where they are not DESIGN.md's (empty where they all are),
// as "--name value" text: the tuned budget (unless `budget` fixes it), the table's departures, the dataset's flags.
// What the experiment prints as its chosen settings.
std::vector<std::string> tuned_arguments(const learner::MethodKind& kind, const Dataset& dataset, const Budget& budget);
// The evaluation command of `run`, printing one JSON object.
std::vector<std::string> eval_arguments(const Run& run, const std::string& run_folder,
                                        const std::string& expert_folder);

}  // namespace imin_app::experiment
