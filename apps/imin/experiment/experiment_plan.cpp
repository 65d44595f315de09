#include "experiment/experiment_plan.hpp"

#include <algorithm>
#include <initializer_list>
#include <set>

namespace imin_app::experiment {
namespace {

// Points per rollout of each dataset's expert (measured: 22 x 301, 11,105, 23,274, 88,164), for the cost guess.
double points_per_rollout(const std::string& dataset) {
  if (dataset == "ring") return 6.6e3;
  if (dataset == "intersection") return 1.1e4;
  if (dataset == "la_1x4") return 2.3e4;
  return 8.8e4;
}

void fill5(double* out, std::initializer_list<double> values) { std::copy(values.begin(), values.end(), out); }

std::vector<Dataset> make_datasets() {
  std::vector<Dataset> out;
  Dataset ring;
  ring.name = ring.scenario = "ring";
  ring.scenario_seed = 1;
  ring.cityflow_version = "current";
  ring.driver_args = {"--driver", "idm", "--idm-spread", "0.1", "--idm-noise", "0.3"};
  ring.paper_vehicles = 22, ring.paper_dense_points = 1996, ring.paper_sparse_points = 40;
  fill5(ring.paper_time_s, {343.506, 376.593, 201.273, 42.061, 16.970});
  fill5(ring.paper_pos_km, {0.028, 0.025, 0.020, 0.023, 0.018});
  out.push_back(ring);

  Dataset intersection;
  intersection.name = intersection.scenario = "intersection";
  intersection.cityflow_version = "current";
  intersection.driver_args = {"--driver", "cityflow"};
  intersection.paper_vehicles = 109, intersection.paper_dense_points = 10960, intersection.paper_sparse_points = 283;
  fill5(intersection.paper_time_s, {39.750, 95.330, 58.580, 14.405, 4.550});
  fill5(intersection.paper_pos_km, {0.144, 0.184, 0.342, 0.032, 0.024});
  out.push_back(intersection);

  Dataset la;
  la.name = la.scenario = "la_1x4";
  la.cityflow_version = "2019";
  la.driver_args = {"--driver", "cityflow"};
  la.paper_dense = "imingail_paper/la_1x4/dense.csv";
  la.paper_sparse = "imingail_paper/la_1x4/sparse.csv";
  la.from_first_step = true;
  la.paper_vehicles = 321, la.paper_dense_points = 23009, la.paper_sparse_points = 1014;
  fill5(la.paper_time_s, {34.617, 33.298, 55.251, 30.475, 19.671});
  fill5(la.paper_pos_km, {0.593, 0.510, 0.698, 0.445, 0.405});
  out.push_back(la);

  Dataset hz;
  hz.name = hz.scenario = "hangzhou_4x4";
  hz.cityflow_version = "2019";
  hz.duration_s = 500.0;
  hz.driver_args = {"--driver", "cityflow"};
  hz.paper_sparse = "imingail_paper/hangzhou_4x4/sparse.csv";
  hz.paper_vehicles = 425, hz.paper_dense_points = 87739, hz.paper_sparse_points = 1481;
  fill5(hz.paper_time_s, {27.142, 175.326, 148.629, 14.973, 5.254});
  fill5(hz.paper_pos_km, {0.318, 0.359, 0.297, 0.196, 0.130});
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

const std::vector<std::string>& table2_methods() {
  static const std::vector<std::string> methods = {"cfm-rs", "cfm-ts", "bc", "gail", "imin-gail", "oracle"};
  return methods;
}

std::string ExpertSpec::folder() const {
  return "experts/" + dataset->name + (rate_percent > 0 ? "-rate" + std::to_string(rate_percent) : "");
}

std::string ExpertSpec::cameras() const {
  return rate_percent > 0 ? "rate:" + number_text(rate_percent / 100.0) : "";
}

std::string Run::key() const {
  std::string key = table + "-" + expert.dataset->name + "-" + method;
  if (!variant.empty()) key += "-" + variant;
  if (expert.rate_percent > 0) key += "-rate" + std::to_string(expert.rate_percent);
  return key + (method == "oracle" ? "" : "-seed" + std::to_string(seed));
}

std::string Run::model_file() const {
  return method.rfind("cfm-", 0) == 0 ? "model.json" : "model.imn";
}

double Run::expected_cost() const {
  const double points = points_per_rollout(expert.dataset->name);
  double per_point = 1e-6;                   // bc, the calibrations, the oracle: a few passes
  if (method == "gail") per_point = 70e-6;   // one iteration, per point
  if (method == "imin-gail") per_point = 100e-6;
  return points * per_point * (method == "gail" || method == "imin-gail" ? 50.0 : 100.0);
}

std::vector<Run> plan_runs(const PlanOptions& options) {
  std::vector<Run> runs;
  const auto add = [&](const std::string& table, const Dataset* d, int rate, const std::string& method,
                       const std::string& variant) {
    const int seeds = method == "oracle" ? 1 : table == "sparsity" ? options.sparsity_seeds : options.seeds;
    for (int seed = 1; seed <= seeds; ++seed) {
      Run run;
      run.table = table;
      run.expert = {d, rate};
      run.method = method;
      run.variant = variant;
      run.seed = seed;
      run.tracks = table == "table2" && seed == 1 && d->name == options.case_study_scenario;
      runs.push_back(run);
    }
  };
  for (const std::string& name : options.scenarios) {
    for (const std::string& method : options.methods) add("table2", find_dataset(name), 0, method, "");
  }
  for (const std::string& name : options.two_step_scenarios) {
    for (const char* method : {"cfm-rs", "bc", "gail"}) {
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
  if (run.method == "oracle") return {};
  const Dataset& d = *run.expert.dataset;
  std::vector<std::string> args = {"train", "--method", run.method, "--scenario", d.scenario, "--scenario-seed",
                                   std::to_string(d.scenario_seed), "--cityflow-version", d.cityflow_version,
                                   "--expert", expert_folder, "--seed", std::to_string(run.seed), "--threads", "1"};
  int iterations = budget.bc_epochs;
  if (run.method == "gail" || run.method == "imin-gail") {
    iterations = d.name == "hangzhou_4x4" ? budget.large_gail_iterations : budget.gail_iterations;
  } else if (run.method == "cfm-rs") {
    iterations = budget.cfm_draws;
  } else if (run.method == "cfm-ts") {
    iterations = budget.cfm_moves;
  }
  args.insert(args.end(), {"--iterations", std::to_string(iterations)});
  if (run.method == "imin-gail" && !run.expert.cameras().empty()) {
    args.insert(args.end(), {"--cameras", run.expert.cameras()});
  }
  if (run.variant == "two-step-interpolator") {
    args.insert(args.end(), {"--two-step", "interpolator", "--interpolator-epochs",
                             std::to_string(budget.interpolator_epochs)});
  } else if (run.variant == "two-step-linear") {
    args.insert(args.end(), {"--two-step", "linear"});
  }
  args.insert(args.end(), {"--out", run_folder + "/" + run.model_file()});
  return args;
}

std::vector<std::string> eval_arguments(const Run& run, const std::string& run_folder, const std::string& expert_folder) {
  const Dataset& d = *run.expert.dataset;
  std::vector<std::string> args = {"eval", "--scenario", d.scenario, "--scenario-seed", std::to_string(d.scenario_seed),
                                   "--cityflow-version", d.cityflow_version, "--expert", expert_folder, "--json"};
  if (run.method == "oracle") {
    args.insert(args.end(), d.driver_args.begin(), d.driver_args.end());
  } else {
    args.insert(args.end(), {"--model", run_folder + "/" + run.model_file()});
  }
  if (d.from_first_step) args.push_back("--expert-from-first-step");
  if (run.tracks) args.insert(args.end(), {"--tracks", run_folder + "/tracks.csv"});
  return args;
}

}  // namespace imin_app::experiment
