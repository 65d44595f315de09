#include "commands/experiment/experiment_plan.hpp"

#include <algorithm>
#include <set>

#include "commands/method_options.hpp"
#include "hal/fatal.hpp"

namespace imin_app::experiment {
namespace {

std::vector<Dataset> make_datasets() {
  std::vector<Dataset> out;
  Dataset ring;
  ring.name = ring.scenario = "ring";
  ring.title = "Ring";
  ring.points_per_rollout = 6.6e3;  // measured: 22 x 301
  ring.paper_table3 = {{"cfm-rs-two-step-interpolator", {343.523, 0.074}},
                       {"gail-two-step-interpolator", {98.184, 0.025}}};
  ring.scenario_seed = 1;
  ring.cityflow_version = "current";
  ring.driver_args = {"--driver", "idm", "--idm-spread", "0.1", "--idm-noise", "0.3"};
  ring.paper_vehicles = 22, ring.paper_dense_points = 1996, ring.paper_sparse_points = 40;
  ring.paper_table2 = {{"cfm-rs", {343.506, 0.028}},
                       {"cfm-ts", {376.593, 0.025}},
                       {"bc", {201.273, 0.020}},
                       {"gail", {42.061, 0.023}},
                       {"imin-gail", {16.970, 0.018}}};
  // Issue 27's choices on the ring's tuning realisation (scenario seed 2; docs/LEARNER.md, "The choice"): GAIL's
  // weak discriminator, 15 iterations; ImIn-GAIL's paper settings, 10 iterations; BC 200 epochs at 1e-4; CFM-RS
  // 300 draws.
  ring.tuned_flags = {{"gail", {"--discriminator-epochs", "1", "--discriminator-lr", "0.0001"}},
                      {"bc", {"--bc-lr", "0.0001"}}};
  ring.tuned_iterations = {{"gail", 15}, {"imin-gail", 10}, {"bc", 200}, {"cfm-rs", 300}};
  ring.released_episode_s = 500;  // runexp_gail.sh's default; our expert's 300 s is reported beside it
  out.push_back(ring);

  Dataset intersection;
  intersection.name = intersection.scenario = "intersection";
  intersection.title = "Intersection";
  intersection.points_per_rollout = 1.1e4;  // measured: 11,105
  intersection.paper_table3 = {{"cfm-rs-two-step-interpolator", {73.791, 0.223}},
                               {"gail-two-step-interpolator", {173.538, 0.499}}};
  intersection.cityflow_version = "current";
  intersection.driver_args = {"--driver", "cityflow"};
  intersection.paper_vehicles = 109, intersection.paper_dense_points = 10960, intersection.paper_sparse_points = 283;
  intersection.paper_table2 = {{"cfm-rs", {39.750, 0.144}},
                               {"cfm-ts", {95.330, 0.184}},
                               {"bc", {58.580, 0.342}},
                               {"gail", {14.405, 0.032}},
                               {"imin-gail", {4.550, 0.024}}};
  // On its realisation 1: GAIL's DESIGN settings, 5 iterations; ImIn-GAIL's stopped gradient with the symmetric
  // generated class, 5 iterations; BC at 1e-4; CFM-RS 300 draws.
  intersection.tuned_flags = {{"imin-gail", {"--stop-discrimination-gradient", "--symmetric-generated"}},
                              {"bc", {"--bc-lr", "0.0001"}}};
  intersection.tuned_iterations = {{"gail", 5}, {"imin-gail", 5}, {"cfm-rs", 300}};
  out.push_back(intersection);

  Dataset la;
  la.name = la.scenario = "la_1x4";
  la.title = "LA 1x4";
  la.points_per_rollout = 2.3e4;  // measured: 23,274
  la.cityflow_version = "2019";
  la.driver_args = {"--driver", "cityflow"};
  la.paper_dense = "imingail_paper/la_1x4/dense.csv";
  la.paper_sparse = "imingail_paper/la_1x4/sparse.csv";
  la.from_first_step = true;
  la.paper_vehicles = 321, la.paper_dense_points = 23009, la.paper_sparse_points = 1014;
  la.paper_table2 = {{"cfm-rs", {34.617, 0.593}},
                     {"cfm-ts", {33.298, 0.510}},
                     {"bc", {55.251, 0.698}},
                     {"gail", {30.475, 0.445}},
                     {"imin-gail", {19.671, 0.405}}};
  // On its realisation 1: GAIL's DESIGN settings, 20 iterations; ImIn-GAIL's paper settings, 35; BC 200 epochs
  // at DESIGN's rate; CFM-RS as DESIGN (100 draws: 0.116417 km against 300 draws' 0.116440).
  la.tuned_iterations = {{"gail", 20}, {"imin-gail", 35}, {"bc", 200}};
  la.released_episode_s = 300;  // runexp_gail_la.sh
  out.push_back(la);

  Dataset hz;
  hz.name = hz.scenario = "hangzhou_4x4";
  hz.title = "HZ 4x4";
  hz.points_per_rollout = 8.8e4;  // measured: 88,164
  hz.cityflow_version = "2019";
  hz.duration_s = 500.0;
  hz.driver_args = {"--driver", "cityflow"};
  hz.paper_sparse = "imingail_paper/hangzhou_4x4/sparse.csv";
  hz.paper_vehicles = 425, hz.paper_dense_points = 87739, hz.paper_sparse_points = 1481;
  hz.paper_table2 = {{"cfm-rs", {27.142, 0.318}},
                     {"cfm-ts", {175.326, 0.359}},
                     {"bc", {148.629, 0.297}},
                     {"gail", {14.973, 0.196}},
                     {"imin-gail", {5.254, 0.130}}};
  // On its realisation 1: GAIL's DESIGN settings, 5 iterations; ImIn-GAIL's paper settings, 5; BC at 1e-4;
  // CFM-RS 300 draws.
  hz.tuned_flags = {{"bc", {"--bc-lr", "0.0001"}}};
  hz.tuned_iterations = {{"gail", 5}, {"imin-gail", 5}, {"cfm-rs", 300}};
  out.push_back(hz);
  return out;
}

std::string number_text(double value) {
  std::string text = std::to_string(value);
  while (!text.empty() && text.back() == '0') text.pop_back();
  if (!text.empty() && text.back() == '.') text.pop_back();
  return text;
}

}  // namespace

const std::vector<Dataset>& datasets() {
  static const std::vector<Dataset> all = make_datasets();
  return all;
}

const Dataset* find_dataset(const std::string& name) {
  for (const Dataset& d : datasets()) {
    if (d.name == name) return &d;
  }
  return nullptr;
}

bool departs_from_design(const learner::MethodKind& kind, const Dataset& dataset, const Budget& budget) {
  return !learner::design_settings(kind).empty() || dataset.tuned_flags.count(kind.name) > 0 ||
         budget.iterations(kind, dataset) != budget.iterations(kind, dataset, true);
}

std::vector<std::string> table2_methods(const learner::MethodTable& table) {
  std::vector<std::string> rows;
  for (const learner::MethodKind& kind : table) {
    rows.push_back(kind.name);
    bool tuned = false;
    for (const Dataset& d : datasets()) tuned = tuned || departs_from_design(kind, d, Budget{});
    if (tuned) rows.push_back(kind.name + "-" + kDesignSettings);
  }
  rows.push_back("oracle");
  return rows;
}

const std::vector<std::string>& table3_methods() {
  static const std::vector<std::string> methods = {"cfm-rs", "bc", "gail"};
  return methods;
}

int Budget::iterations(const learner::MethodKind& kind, const Dataset& dataset, bool design) const {
  const auto tuned = dataset.tuned_iterations.find(kind.name);
  const bool large = kind.budget == learner::ExperimentBudget::adversarial && dataset.name == "hangzhou_4x4";
  const bool fixed = given.count(kind.budget) > 0 || (large && large_given);
  if (!design && tuned != dataset.tuned_iterations.end() && !fixed) return tuned->second;
  switch (kind.budget) {
    case learner::ExperimentBudget::adversarial:
      return dataset.name == "hangzhou_4x4" ? large_gail_iterations : gail_iterations;
    case learner::ExperimentBudget::bc_epochs:
      return bc_epochs;
    case learner::ExperimentBudget::random_draws:
      return cfm_draws;
    case learner::ExperimentBudget::tabu_moves:
      return cfm_moves;
  }
  return bc_epochs;
}

std::string ExpertSpec::folder() const {
  return "experts/" + dataset->name + (rate_percent > 0 ? "-rate" + std::to_string(rate_percent) : "");
}

std::string ExpertSpec::cameras() const { return rate_percent > 0 ? "rate:" + number_text(rate_percent / 100.0) : ""; }

std::string Run::key() const {
  std::string key = table + "-" + expert.dataset->name + "-" + method;
  if (!variant.empty()) key += "-" + variant;
  if (expert.rate_percent > 0) key += "-rate" + std::to_string(expert.rate_percent);
  return key + (method == "oracle" || method == kTopSpeed ? "" : "-seed" + std::to_string(seed));
}

std::string Run::model_file() const {
  return kind != nullptr && kind->trains == learner::Trains::krauss ? "model.json" : "model.imn";
}

double Run::expected_cost() const {
  return expert.dataset->points_per_rollout * (kind != nullptr ? kind->relative_cost : 1e-4);
}

std::vector<Run> plan_runs(const PlanOptions& options) {
  std::vector<Run> runs;
  const auto add = [&](const std::string& table, const Dataset* d, int rate, const std::string& method,
                       const std::string& variant) {
    const learner::MethodKind* kind = learner::find_method(method, *options.table);
    if (variant == kDesignSettings && kind != nullptr && !departs_from_design(*kind, *d, options.budget)) {
      return;  // DESIGN's settings are this row's own on this dataset
    }
    const int seeds = method == "oracle" || method == kTopSpeed ? 1
                      : table == "sparsity"                     ? options.sparsity_seeds
                      : variant == kDesignSettings              ? std::min(options.seeds, options.design_seeds)
                                                                : options.seeds;
    for (int seed = 1; seed <= seeds; ++seed) {
      Run run;
      run.table = table;
      run.expert = {d, rate};
      run.method = method;
      run.kind = kind;
      run.variant = variant;
      run.seed = seed;
      // The case study: the seed-1 runs of each method's own row (not its DESIGN row) on its dataset.
      run.tracks = table == "table2" && seed == 1 && d->name == options.case_study_scenario && variant.empty();
      runs.push_back(run);
    }
  };
  const std::string design_suffix = std::string("-") + kDesignSettings;
  if (options.paper) {  // the paper's protocol: each method's row (not its DESIGN row), the oracle and top speed
    for (const std::string& name : options.scenarios) {
      for (const std::string& row : options.methods) {
        if (row.find(design_suffix) != std::string::npos) continue;
        add(kPaperTable, find_dataset(name), 0, row, "");
        if (row == "oracle") add(kPaperTable, find_dataset(name), 0, kTopSpeed, "");
      }
    }
  }
  if (!options.strict) return runs;
  for (const std::string& name : options.scenarios) {
    for (const std::string& row : options.methods) {
      const bool design = row.size() > design_suffix.size() &&
                          row.compare(row.size() - design_suffix.size(), design_suffix.size(), design_suffix) == 0;
      if (design) {
        add("table2", find_dataset(name), 0, row.substr(0, row.size() - design_suffix.size()), kDesignSettings);
      } else {
        add("table2", find_dataset(name), 0, row, "");
      }
    }
  }
  for (const std::string& name : options.two_step_scenarios) {
    for (const std::string& method : table3_methods()) {
      for (const char* variant : {"two-step-interpolator", "two-step-linear"}) {
        add("table3", find_dataset(name), 0, method, variant);
      }
    }
  }
  for (const std::string& name : options.sparsity_scenarios) {
    for (int rate : options.sparsity_rates_percent) add("sparsity", find_dataset(name), rate, "imin-gail", "");
  }
  return runs;
}

std::vector<ExpertSpec> plan_experts(const std::vector<Run>& runs) {
  std::vector<ExpertSpec> out;
  std::set<std::string> seen;
  for (const Run& run : runs) {
    // A sampled expert's dense points are its dataset's; the dataset's own expert is made first.
    for (const ExpertSpec& e : {ExpertSpec{run.expert.dataset, 0}, run.expert}) {
      if (seen.insert(e.folder()).second) out.push_back(e);
    }
  }
  return out;
}

std::vector<std::string> train_arguments(const Run& run, const Budget& budget, const std::string& run_folder,
                                         const std::string& expert_folder) {
  if (run.method == "oracle" || run.method == kTopSpeed) return {};
  IMIN_ASSERT(run.kind != nullptr && run.kind->name == run.method, "a method's run carries its row");
  const Dataset& d = *run.expert.dataset;
  if (run.table == kPaperTable && !learner::has_option(*run.kind, "gamma")) {
    // BC and the calibrations train as they do in Table 2 (the released code caps them at test time only), each
    // epoch or draw tested as released for the released selection (--protocol paper changes only that curve).
    Run strict = run;
    strict.table = "table2";
    std::vector<std::string> args = train_arguments(strict, budget, run_folder, expert_folder);
    const auto out = std::find(args.begin(), args.end(), "--out");
    args.insert(out,
                {"--protocol", "paper", "--curve-every", "1", "--curve-episode", std::to_string(d.released_episode_s)});
    if (d.from_first_step) args.insert(std::find(args.begin(), args.end(), "--out"), "--expert-from-first-step");
    return args;
  }
  std::vector<std::string> args = {"train",
                                   "--method",
                                   run.method,
                                   "--scenario",
                                   d.scenario,
                                   "--scenario-seed",
                                   std::to_string(d.scenario_seed),
                                   "--cityflow-version",
                                   d.cityflow_version,
                                   "--expert",
                                   expert_folder,
                                   "--seed",
                                   std::to_string(run.seed),
                                   "--threads",
                                   "1"};
  if (run.table == kPaperTable) {  // GAIL and ImIn-GAIL as the released code trains them (train_command.cpp)
    // Every checkpoint is tested as released (the curve), for the released selection that Table 2 under the paper's
    // protocol reports beside the last iterate, flagged.
    args.insert(args.end(), {"--iterations", std::to_string(budget.paper_iterations), "--protocol", "paper",
                             "--curve-every", "1", "--curve-episode", std::to_string(d.released_episode_s)});
    if (d.from_first_step) args.push_back("--expert-from-first-step");
    args.insert(args.end(), {"--out", run_folder + "/" + run.model_file()});
    return args;
  }
  args.insert(args.end(),
              {"--iterations", std::to_string(budget.iterations(*run.kind, d, run.variant == kDesignSettings))});
  if (run.kind->needs_cameras && !run.expert.cameras().empty()) {
    args.insert(args.end(), {"--cameras", run.expert.cameras()});
  }
  if (d.policy_stop_lines) args.push_back("--policy-stop-lines");
  if (run.variant == "two-step-interpolator") {
    args.insert(args.end(),
                {"--two-step", "interpolator", "--interpolator-epochs", std::to_string(budget.interpolator_epochs)});
  } else if (run.variant == "two-step-linear") {
    args.insert(args.end(), {"--two-step", "linear"});
  }
  const auto tuned = d.tuned_flags.find(run.method);
  if (run.variant == kDesignSettings) {
    // DESIGN.md's value of every option the defaults or this dataset's tuning moved away from it.
    for (const learner::MethodOption& option : run.kind->options) {
      const double design = option.design.value_or(option.fallback);
      const bool retuned = tuned != d.tuned_flags.end() && std::find(tuned->second.begin(), tuned->second.end(),
                                                                     "--" + option.name) != tuned->second.end();
      if (design == option.fallback && !retuned) continue;
      if (option.type == learner::MethodOption::Type::flag) {
        args.push_back("--" + option.name + (design != 0.0 ? "=true" : "=false"));
      } else {
        args.insert(args.end(), {"--" + option.name, setting_text(option, design)});
      }
    }
  } else if (tuned != d.tuned_flags.end()) {
    args.insert(args.end(), tuned->second.begin(), tuned->second.end());
  }
  args.insert(args.end(), {"--out", run_folder + "/" + run.model_file()});
  return args;
}

std::vector<std::string> tuned_arguments(const learner::MethodKind& kind, const Dataset& dataset,
                                         const Budget& budget) {
  std::vector<std::string> out;
  const auto count = dataset.tuned_iterations.find(kind.name);
  if (count != dataset.tuned_iterations.end() && budget.iterations(kind, dataset) == count->second) {
    out.push_back("--iterations " + std::to_string(count->second));
  }
  for (const auto& [name, design] : learner::design_settings(kind)) {
    for (const learner::MethodOption& option : kind.options) {
      if (option.name != name) continue;
      if (option.type == learner::MethodOption::Type::flag) {
        out.push_back("--" + name + (option.fallback != 0.0 ? "" : "=false"));
      } else {
        out.push_back("--" + name + " " + setting_text(option, option.fallback));
      }
    }
  }
  const auto tuned = dataset.tuned_flags.find(kind.name);
  if (tuned == dataset.tuned_flags.end()) return out;
  for (const std::string& flag : tuned->second) {
    if (flag.rfind("--", 0) == 0 || out.empty()) {
      out.push_back(flag);
    } else {
      out.back() += " " + flag;
    }
  }
  return out;
}

std::vector<std::string> eval_arguments(const Run& run, const std::string& run_folder,
                                        const std::string& expert_folder) {
  const Dataset& d = *run.expert.dataset;
  std::vector<std::string> args = {"eval",
                                   "--scenario",
                                   d.scenario,
                                   "--scenario-seed",
                                   std::to_string(d.scenario_seed),
                                   "--cityflow-version",
                                   d.cityflow_version,
                                   "--expert",
                                   expert_folder,
                                   "--json"};
  if (run.table == kPaperTable) {
    // The released test: the cap, a Beta draw of seed 500, the released metrics over its episode (the stop-line rule
    // is the cap's: CityFlow's own speed keeps to them).
    args.insert(args.end(), {"--protocol", "paper", "--episode", std::to_string(d.released_episode_s)});
    if (run.method == "oracle") {
      args.insert(args.end(), d.driver_args.begin(), d.driver_args.end());
    } else if (run.method == kTopSpeed) {
      args.push_back("--top-speed");
    } else {
      args.insert(args.end(), {"--model", run_folder + "/" + run.model_file()});
    }
  } else if (run.method == "oracle") {
    args.insert(args.end(), d.driver_args.begin(), d.driver_args.end());
  } else {
    args.insert(args.end(), {"--model", run_folder + "/" + run.model_file()});
    if (d.policy_stop_lines) args.push_back("--policy-stop-lines");
  }
  if (d.from_first_step) args.push_back("--expert-from-first-step");
  if (run.tracks) args.insert(args.end(), {"--tracks", run_folder + "/tracks.csv"});
  return args;
}

}  // namespace imin_app::experiment
