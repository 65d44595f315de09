#include "commands/experiment_command.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "commands/experiment/experiment_experts.hpp"
#include "commands/experiment/experiment_plan.hpp"
#include "commands/experiment/experiment_plots.hpp"
#include "commands/experiment/experiment_tables.hpp"
#include "commands/method_options.hpp"
#include "io/atomic_file.hpp"
#include "io/child_process.hpp"
#include "io/folder_lock.hpp"
#include "io/interruption.hpp"
#include "io/value_or_throw.hpp"
#include "kernel/spec/cityflow_scenario.hpp"

namespace imin_app {
namespace {

namespace fs = std::filesystem;
namespace ex = experiment;
using nlohmann::json;

struct ExperimentOptions {
  std::string scenarios = "ring,intersection,la_1x4,hangzhou_4x4";
  std::string methods = "imin-gail,gail,bc,cfm-rs,cfm-ts,oracle";
  std::string two_step_scenarios = "default";
  std::string sparsity_scenarios = "default";
  std::string rates = "2,20,40,60,80,100";
  int seeds = 5;
  int sparsity_seeds = 5;
  int design_seeds = 5;
  int jobs = 0;
  bool quick = false;
  std::string protocol = "strict";  // strict, paper or both
  std::string out;
  int iterations = 0, large_iterations = 0, bc_epochs = 0, cfm_draws = 0, cfm_moves = 0, interpolator_epochs = 0;
};

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

std::string read_text(const fs::path& path) { return value_or_throw(kernel::spec::read_text_file(path.string())); }

std::string join(const std::vector<std::string>& args) {
  std::string out;
  for (const std::string& a : args) out += (out.empty() ? "" : " ") + a;
  return out;
}

// The plan from the options; a bad name or number is refused naming the option.
ex::PlanOptions plan_options(const ExperimentOptions& o) {
  ex::PlanOptions plan;
  const auto datasets_of = [](const std::string& option, const std::string& text) {
    std::vector<std::string> names = split(text);
    for (const std::string& n : names) {
      if (ex::find_dataset(n) == nullptr) {
        throw std::runtime_error(option + " " + text + ": unknown dataset '" + n +
                                 "'; expected ring, intersection, la_1x4 or hangzhou_4x4");
      }
    }
    return names;
  };
  plan.scenarios = datasets_of("--scenarios", o.scenarios);
  // Each method listed brings its DESIGN-settings row where it has one (unless --design-seeds 0).
  const std::vector<std::string> known = ex::table2_methods();
  for (const std::string& m : split(o.methods)) {
    if (std::find(known.begin(), known.end(), m) == known.end()) {
      throw std::runtime_error("--methods " + o.methods + ": unknown method '" + m + "'; expected " +
                               learner::method_names(learner::builtin_methods(), ", ") + " or oracle");
    }
    if (std::find(plan.methods.begin(), plan.methods.end(), m) == plan.methods.end()) plan.methods.push_back(m);
    const std::string design = m + "-" + ex::kDesignSettings;
    if (o.design_seeds > 0 && std::find(known.begin(), known.end(), design) != known.end() &&
        std::find(plan.methods.begin(), plan.methods.end(), design) == plan.methods.end()) {
      plan.methods.push_back(design);
    }
  }
  // Table 3 is on Ring and Intersection, as in the paper (of those that are run); the sparsity study, on every dataset
  // of Table 2 (the paper shows two).
  std::vector<std::string> small;
  for (const std::string& n : plan.scenarios) {
    if (n == "ring" || n == "intersection") small.push_back(n);
  }
  plan.two_step_scenarios = o.two_step_scenarios == "default" ? small
                            : o.two_step_scenarios == "none"
                                ? std::vector<std::string>{}
                                : datasets_of("--two-step-scenarios", o.two_step_scenarios);
  plan.sparsity_scenarios = o.sparsity_scenarios == "default" ? plan.scenarios
                            : o.sparsity_scenarios == "none"
                                ? std::vector<std::string>{}
                                : datasets_of("--sparsity-scenarios", o.sparsity_scenarios);
  for (const std::string& r : split(o.rates)) {
    int rate = 0;
    try {
      rate = std::stoi(r);
    } catch (const std::exception&) {
      rate = 0;
    }
    if (rate < 1 || rate > 100 || std::to_string(rate) != r) {
      throw std::runtime_error("--rates " + o.rates + ": '" + r + "' is not a whole percentage from 1 to 100");
    }
    plan.sparsity_rates_percent.push_back(rate);
  }
  plan.strict = o.protocol != "paper";
  plan.paper = o.protocol != "strict";
  plan.seeds = o.seeds;
  plan.sparsity_seeds = std::min(o.seeds, o.sparsity_seeds);
  plan.design_seeds = std::min(o.seeds, o.design_seeds);
  if (o.quick) {  // the README's main job: one seed, small budgets
    plan.budget.gail_iterations = plan.budget.large_gail_iterations = 20;
    plan.budget.bc_epochs = 20;
    plan.budget.cfm_draws = 30;
    plan.budget.cfm_moves = 10;
    plan.budget.interpolator_epochs = 20;
    plan.budget.paper_iterations = 20;
  }
  // A budget given here is every run's: the datasets' tuned counts (docs/LEARNER.md) do not replace it.
  using learner::ExperimentBudget;
  if (o.iterations > 0) {
    plan.budget.gail_iterations = plan.budget.large_gail_iterations = plan.budget.paper_iterations = o.iterations;
    plan.budget.given.insert(ExperimentBudget::adversarial);
  }
  if (o.large_iterations > 0) plan.budget.large_gail_iterations = o.large_iterations, plan.budget.large_given = true;
  if (o.bc_epochs > 0) plan.budget.bc_epochs = o.bc_epochs, plan.budget.given.insert(ExperimentBudget::bc_epochs);
  if (o.cfm_draws > 0) plan.budget.cfm_draws = o.cfm_draws, plan.budget.given.insert(ExperimentBudget::random_draws);
  if (o.cfm_moves > 0) plan.budget.cfm_moves = o.cfm_moves, plan.budget.given.insert(ExperimentBudget::tabu_moves);
  if (o.interpolator_epochs > 0) plan.budget.interpolator_epochs = o.interpolator_epochs;
  return plan;
}

// Runs one grid run in `root` (training, then evaluation) unless its result.json from the same commands is there.
ex::RunResult run_one(const ex::Run& run, const ex::Budget& budget, const fs::path& root, const std::string& program,
                      bool* kept) {
  const std::string folder = "runs/" + run.key();
  const std::string expert = run.expert.folder();
  const std::vector<std::string> train = ex::train_arguments(run, budget, folder, expert);
  const std::vector<std::string> eval = ex::eval_arguments(run, folder, expert);
  const fs::path result_path = root / folder / "result.json";
  if (fs::exists(result_path)) {
    const json previous = json::parse(read_text(result_path), nullptr, false);
    // Compared as JSON values: a damaged file (a field of another type) is simply not a match.
    if (previous.is_object() && previous.contains("train_command") && previous["train_command"] == json(train) &&
        previous.contains("eval_command") && previous["eval_command"] == json(eval)) {
      *kept = true;
      return ex::result_from_json(previous, run, result_path.string());
    }
  }
  *kept = false;
  // An interrupted run's folder is kept: its `imin train` continues from the checkpoint when the command is the
  // same, and starts over otherwise (train_command.cpp); eval.json is remade.
  fs::create_directories(root / folder);
  ex::RunResult result;
  result.run = run;
  const auto child = [&](const std::vector<std::string>& args, const std::string& stdout_name,
                         const std::string& stderr_name) {
    // Children run in the experiment's folder, so the commands recorded are the same wherever it is.
    // Standard output goes to a .part file renamed when the child succeeds: a killed child leaves no half-written
    // eval.json.
    const fs::path written = root / folder / stdout_name;
    const fs::path part = written.string() + ".part";
    const ChildOutcome outcome =
        run_child(program, args, part.string(), (root / folder / stderr_name).string(), root.string());
    if (outcome.ok) fs::rename(part, written);
    if (!outcome.ok && interruption_signal() != 0) {
      throw Interrupted(interruption_signal(), run.key() + " stopped");
    }
    if (!outcome.ok) {
      throw std::runtime_error(run.key() + ": imin " + join(args) + ": " + outcome.how + " (see " +
                               (root / folder / stderr_name).string() + ")");
    }
    return outcome.seconds;
  };
  if (!train.empty()) result.train_seconds = child(train, "train.stdout", "train.stderr");
  json selection = json::object();
  if (run.table == ex::kPaperTable && !train.empty()) {
    const fs::path log = root / folder / (run.model_file() + ".train.log");
    if (fs::exists(log)) ex::add_released_selection(read_text(log), &selection);
  }
  result.eval_seconds = child(eval, "eval.json", "eval.stderr");
  const json metrics = json::parse(read_text(root / folder / "eval.json"), nullptr, false);
  if (metrics.is_discarded()) throw std::runtime_error((root / folder / "eval.json").string() + ": not JSON");
  json record = metrics;
  if (run.table == ex::kPaperTable) ex::add_paper_metrics(metrics, (root / folder / "eval.json").string(), &record);
  for (const auto& [name, value] : selection.items()) record[name] = value;
  record["train_seconds"] = result.train_seconds;
  record["eval_seconds"] = result.eval_seconds;
  result = ex::result_from_json(record, run, (root / folder / "eval.json").string());
  write_file_or_throw(result_path, ex::result_json(result, train, eval).dump(2) + "\n");
  return result;
}

// Every run of the grid, the longest first (so that the last ones to finish are short; results do not depend on the
// order), `jobs` at once, each printed as it finishes; `kept` counts those kept from an earlier invocation.
std::vector<ex::RunResult> run_grid(const std::vector<ex::Run>& runs, const ex::Budget& budget, const fs::path& root,
                                    const std::string& program, int jobs, std::size_t* kept) {
  std::vector<std::size_t> order(runs.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return runs[a].expected_cost() > runs[b].expected_cost(); });
  std::vector<ex::RunResult> results(runs.size());
  std::mutex print_mutex;
  std::size_t finished = 0;
  const std::vector<std::string> failures = run_pool(runs.size(), jobs, [&](std::size_t k) {
    const ex::Run& run = runs[order[k]];
    bool was_kept = false;
    results[order[k]] = run_one(run, budget, root, program, &was_kept);
    const ex::RunResult& r = results[order[k]];
    const std::lock_guard<std::mutex> lock(print_mutex);
    ++finished;
    *kept += was_kept ? 1 : 0;
    std::printf("[%zu/%zu] %s: rmse_time %.3f s, rmse_pos %.3f km, rmse_speed %.3f m/s (%s)\n", finished, runs.size(),
                run.key().c_str(), r.rmse_time_s, r.rmse_pos_km, r.rmse_speed_mps,
                was_kept ? "kept from an earlier run"
                         : (std::to_string(static_cast<int>(r.train_seconds + r.eval_seconds + 0.5)) + " s").c_str());
    std::fflush(stdout);
  });
  if (interruption_signal() != 0) {
    throw Interrupted(interruption_signal(), std::to_string(finished) + " of " + std::to_string(runs.size()) +
                                                 " runs finished and kept in " + root.string() +
                                                 "; rerun the same command to continue");
  }
  if (!failures.empty()) {
    for (const std::string& f : failures) std::fprintf(stderr, "imin experiment: %s\n", f.c_str());
    throw std::runtime_error(std::to_string(failures.size()) + " of " + std::to_string(runs.size()) +
                             " runs failed (the others are kept); rerun the same command to redo only those");
  }
  return results;
}

// The tables of the grid's results.
struct Tables {
  json t1, t2, t3, sparsity, paper;
};

// A strict table: this invocation's (`made`), or the folder's `name` when only the paper's protocol ran (it leaves
// the strict tables as they are); empty when there is none.
json strict_table(const fs::path& root, const json& made, const char* name) {
  if (!made.empty() || !fs::exists(root / name)) return made;
  const json strict = json::parse(read_text(root / name), nullptr, false);
  return strict.is_object() ? strict : json::object();
}

// The strict Table 2 the paper's protocol is set beside.
json strict_table2(const fs::path& root, const json& t2) { return strict_table(root, t2, "table2.json"); }

// Writes every table as .json, .csv and .md.
void write_tables(const fs::path& root, const Tables& t) {
  write_file_or_throw(root / "table1.json", t.t1.dump(2) + "\n");
  write_file_or_throw(root / "table1.md", ex::table1_markdown(t.t1));
  for (const auto& [name, table] :
       {std::pair<const char*, const json*>{"table2", &t.t2}, {"table3", &t.t3}, {"sparsity", &t.sparsity}}) {
    if (table->empty()) continue;
    write_file_or_throw(root / (std::string(name) + ".json"), table->dump(2) + "\n");
    write_file_or_throw(root / (std::string(name) + ".csv"), ex::table_csv(*table));
  }
  if (!t.t2.empty()) {
    write_file_or_throw(root / "table2.md", ex::table2_markdown(t.t2));
    const json paired = ex::paired_json(t.t2);
    write_file_or_throw(root / "paired.json", paired.dump(2) + "\n");
    write_file_or_throw(root / "paired.md", ex::paired_markdown(paired));
  }
  if (!t.t3.empty()) write_file_or_throw(root / "table3.md", ex::table3_markdown(t.t3, t.t2));
  if (!t.sparsity.empty()) write_file_or_throw(root / "sparsity.md", ex::sparsity_markdown(t.sparsity));
  if (!t.paper.empty()) {
    write_file_or_throw(root / "table2-paper.json", t.paper.dump(2) + "\n");
    write_file_or_throw(root / "table2-paper.csv", ex::table_csv(t.paper));
    write_file_or_throw(root / "table2-paper.md", ex::paper_protocol_markdown(t.paper, strict_table2(root, t.t2)));
  }
}

// Writes timing.md after experiment.json, so that it ends with this invocation's wall time: from this invocation's
// strict tables, or, for the paper's protocol alone, from the strict tables the folder already has (if any).
void write_timing(const fs::path& root, const Tables& t, const json& record) {
  const json t2 = strict_table2(root, t.t2);
  if (t2.empty()) return;
  write_file_or_throw(root / "timing.md", ex::timing_markdown(t2, strict_table(root, t.t3, "table3.json"),
                                                              strict_table(root, t.sparsity, "sparsity.json"), record));
}

// Draws the case-study figure (from the runs that wrote tracks) and the sparsity figure; returns their paths.
std::vector<std::string> draw_figures(const fs::path& root, const std::vector<ex::Run>& runs, const json& sparsity) {
  std::vector<std::string> figures;
  std::map<std::string, std::string> tracks;
  for (const ex::Run& run : runs) {
    if (run.tracks && run.method != "oracle") tracks[run.method] = (root / "runs" / run.key() / "tracks.csv").string();
  }
  if (!tracks.empty()) {
    ex::plot_case_study(root.string(), tracks);
    figures.push_back((root / "case_study.png").string());
  }
  if (!sparsity.empty()) {
    ex::plot_sparsity(root.string(), sparsity);
    figures.push_back((root / "sparsity.png").string());
  }
  return figures;
}

// What experiment.json records: the grid, its budgets and each invocation of the command on this folder (so that a
// folder finished by a rerun still shows what the runs took when they were made).
// The settings each method trains with on each dataset of the plan where they are not DESIGN.md's (issue 27's
// choices on the tuning realisations, docs/LEARNER.md): one line per such (dataset, method), "ring gail:
// --discriminator-epochs 1 --discriminator-lr 0.0001", and the same as JSON for experiment.json.
std::vector<std::string> tuned_settings_lines(const ex::PlanOptions& plan, json* record) {
  std::vector<std::string> lines;
  *record = json::object();
  for (const std::string& name : plan.scenarios) {
    const ex::Dataset* d = ex::find_dataset(name);
    if (d == nullptr) continue;
    for (const learner::MethodKind& kind : *plan.table) {
      if (std::find(plan.methods.begin(), plan.methods.end(), kind.name) == plan.methods.end()) continue;
      const std::vector<std::string> flags = ex::tuned_arguments(kind, *d, plan.budget);
      if (flags.empty()) continue;
      std::string line = name + " " + kind.name + ":";
      for (const std::string& f : flags) line += " " + f;
      lines.push_back(line);
      (*record)[name][kind.name] = flags;
    }
  }
  return lines;
}

json experiment_record(const fs::path& root, const ExperimentOptions& o, const ex::PlanOptions& plan, std::size_t runs,
                       std::size_t experts, std::size_t kept, int jobs, const std::vector<ex::RunResult>& results,
                       double wall) {
  json invocations = json::array();
  if (fs::exists(root / "experiment.json")) {
    const json previous = json::parse(read_text(root / "experiment.json"), nullptr, false);
    if (previous.is_object() && previous.contains("invocations") && previous["invocations"].is_array()) {
      invocations = previous["invocations"];
    }
  }
  invocations.push_back({{"wall_seconds", wall}, {"runs_made", runs - kept}, {"jobs", jobs}, {"protocol", o.protocol}});
  double run_seconds = 0.0;
  for (const ex::RunResult& r : results) run_seconds += r.train_seconds + r.eval_seconds;
  json tuned;
  tuned_settings_lines(plan, &tuned);
  json stop_lines = json::object();
  for (const std::string& name : plan.scenarios) {
    if (const ex::Dataset* d = ex::find_dataset(name)) stop_lines[name] = d->policy_stop_lines;
  }
  return {{"runs", runs},
          {"protocol", o.protocol},
          {"runs_kept_from_earlier", kept},
          {"experts", experts},
          {"jobs", jobs},
          {"seeds", plan.seeds},
          {"sparsity_seeds", plan.sparsity_seeds},
          {"design_seeds", plan.design_seeds},
          {"quick", o.quick},
          {"budget",
           {{"gail_iterations", plan.budget.gail_iterations},
            {"hangzhou_gail_iterations", plan.budget.large_gail_iterations},
            {"bc_epochs", plan.budget.bc_epochs},
            {"cfm_rs_draws", plan.budget.cfm_draws},
            {"cfm_ts_moves", plan.budget.cfm_moves},
            {"interpolator_epochs", plan.budget.interpolator_epochs}}},
          {"tuned_settings", tuned},
          {"policy_stop_lines", stop_lines},
          {"run_seconds_summed", run_seconds},
          {"wall_seconds", wall},
          {"invocations", invocations}};
}

void run_experiment(const ExperimentOptions& o) {
  const auto started = std::chrono::steady_clock::now();
  const ex::PlanOptions plan = plan_options(o);
  const std::vector<ex::Run> runs = ex::plan_runs(plan);
  const std::vector<ex::ExpertSpec> experts = ex::plan_experts(runs);
  const fs::path root = fs::absolute(o.out);
  fs::create_directories(root);
  const FolderLock folder_lock((root / "experiment.lock").string());
  const std::string program = this_program();
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::printf("imin experiment: %zu runs on %zu experts, %d at a time, in %s\n", runs.size(), experts.size(), jobs,
              root.c_str());
  json tuned;
  // The strict protocol's choices (the paper's trains GAIL and ImIn-GAIL as released, without them).
  for (const std::string& line : plan.strict ? tuned_settings_lines(plan, &tuned) : std::vector<std::string>{}) {
    std::printf("  chosen settings (docs/LEARNER.md) %s\n", line.c_str());
  }
  if (plan.paper) {
    std::printf(
        "  the paper's protocol: GAIL and ImIn-GAIL trained as released (train --protocol paper, %d "
        "episodes), BC and CFM as in Table 2, every run tested as released (eval --protocol paper)\n",
        plan.budget.paper_iterations);
  }
  for (const std::string& name : plan.strict ? plan.scenarios : std::vector<std::string>{}) {
    const ex::Dataset* d = ex::find_dataset(name);
    if (d != nullptr && d->policy_stop_lines) {
      std::printf("  %s: the policy keeps to stop lines in training and evaluation (--policy-stop-lines)\n",
                  name.c_str());
    }
  }
  std::fflush(stdout);
  std::vector<std::pair<const ex::Dataset*, ex::ExpertStats>> table1;
  for (const ex::ExpertSpec& e : experts) {
    const ex::ExpertStats stats = ex::prepare_expert(e, root.string(), program);
    if (e.rate_percent == 0) table1.emplace_back(e.dataset, stats);
  }
  std::size_t kept = 0;
  const std::vector<ex::RunResult> results = run_grid(runs, plan.budget, root, program, jobs, &kept);
  const Tables tables{ex::table1_json(table1), ex::table_json(results, "table2"), ex::table_json(results, "table3"),
                      ex::table_json(results, "sparsity"), ex::table_json(results, ex::kPaperTable)};
  write_tables(root, tables);
  const std::vector<std::string> figures = draw_figures(root, runs, tables.sparsity);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  json record = experiment_record(root, o, plan, runs.size(), experts.size(), kept, jobs, results, wall);
  if (!plan.strict && fs::exists(root / "experiment.json")) {
    // The paper's protocol alone in a folder of the strict grid: the strict record stays, this one beside it.
    json previous = json::parse(read_text(root / "experiment.json"), nullptr, false);
    if (previous.is_object() && previous.contains("runs") && previous.value("protocol", "strict") != "paper") {
      const json invocations = record["invocations"];
      record.erase("invocations");
      previous["paper"] = record;
      previous["invocations"] = invocations;
      record = previous;
    }
  }
  write_file_or_throw(root / "experiment.json", record.dump(2) + "\n");
  write_timing(root, tables, record);
  if (!tables.t2.empty()) {
    std::printf("\nTable 2 (RMSE, mean ± std over %d seed%s):\n\n%s", plan.seeds, plan.seeds == 1 ? "" : "s",
                ex::table2_markdown(tables.t2).c_str());
  }
  if (!tables.paper.empty()) {
    std::printf("\nTable 2 under the paper's protocol (docs/RESULTS.md):\n\n%s",
                ex::paper_protocol_markdown(tables.paper, strict_table2(root, tables.t2)).c_str());
  }
  std::printf("\nwrote %s/: %s (.md, .csv, .json), experiment.json; %.0f s\n", root.c_str(),
              plan.strict && plan.paper ? "table1-3, sparsity, paired, timing and table2-paper"
              : plan.paper              ? "table1 and table2-paper"
                                        : "table1-3, sparsity, paired and timing",
              wall);
  for (const std::string& f : figures) std::printf("plot: %s (and .svg)\n", f.c_str());
}

}  // namespace

void add_experiment_command(CLI::App& app) {
  auto o = std::make_shared<ExperimentOptions>();
  CLI::App* command =
      app.add_subcommand("experiment", "Regenerate the paper's tables and figures over scenarios and seeds");
  command->add_option("--scenarios", o->scenarios, "Table 2's datasets (ring, intersection, la_1x4, hangzhou_4x4)")
      ->capture_default_str();
  command->add_option("--methods", o->methods, "Table 2's methods")->capture_default_str();
  CLI::Option* seeds = command->add_option("--seeds", o->seeds, "Training seeds per method (1..N; --quick: 1)")
                           ->check(CLI::Range(1, 100))
                           ->capture_default_str();
  command->add_option("--jobs", o->jobs, "Runs at once (default: the processor count); results do not depend on it")
      ->check(CLI::Range(1, 256));
  command->add_flag("--quick", o->quick, "Small budgets (20 iterations; the README's main job uses this on ring)");
  command
      ->add_option("--two-step-scenarios", o->two_step_scenarios,
                   "Table 3's datasets (default: ring and intersection among --scenarios; none: skip)")
      ->capture_default_str();
  command
      ->add_option("--sparsity-scenarios", o->sparsity_scenarios,
                   "The sparsity study's datasets (default: every one of --scenarios; none: skip)")
      ->capture_default_str();
  command
      ->add_option("--sparsity-seeds", o->sparsity_seeds,
                   "Seeds of the sparsity study (at most --seeds; default 5, the paper's)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  command
      ->add_option("--design-seeds", o->design_seeds,
                   "Seeds of the DESIGN-settings rows of Table 2 (at most --seeds; default 5; 0: none)")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  command->add_option("--rates", o->rates, "The sparsity study's sampling rates, percent")->capture_default_str();
  command->add_option("--iterations", o->iterations, "GAIL and ImIn-GAIL iterations (default 50; --quick 20)")
      ->check(CLI::Range(1, 100000));
  command->add_option("--hangzhou-iterations", o->large_iterations, "The same on hangzhou_4x4 (default 50; --quick 20)")
      ->check(CLI::Range(1, 100000));
  command->add_option("--bc-epochs", o->bc_epochs, "BC epochs (default 50; --quick 20)")->check(CLI::Range(1, 100000));
  command->add_option("--cfm-draws", o->cfm_draws, "CFM-RS draws (default 100; --quick 30)")
      ->check(CLI::Range(1, 100000));
  command->add_option("--cfm-moves", o->cfm_moves, "CFM-TS moves (default 30; --quick 10)")
      ->check(CLI::Range(1, 100000));
  command
      ->add_option("--interpolator-epochs", o->interpolator_epochs,
                   "Two-step: the interpolator's pretraining epochs (default 50; --quick 20)")
      ->check(CLI::Range(1, 100000));
  command
      ->add_option("--protocol", o->protocol,
                   "strict (DESIGN.md's: Table 2, Table 3, the sparsity study), paper (Table 2 under the paper's "
                   "released protocol, with its sanity rows: table2-paper) or both")
      ->check(CLI::IsMember({"strict", "paper", "both"}))
      ->capture_default_str();
  command->add_option("--out", o->out, "The experiment's folder")->required();
  command->callback([o, seeds] {
    ExperimentOptions options = *o;
    if (options.quick && seeds->count() == 0) options.seeds = 1;
    install_interruption_handlers();
    try {
      run_experiment(options);
    } catch (const Interrupted&) {
      throw;
    } catch (const std::exception& error) {
      // A child stopped by the signal fails its step; what the user needs to know is that nothing was lost.
      if (interruption_signal() != 0) {
        throw Interrupted(interruption_signal(),
                          "finished runs are kept in " + options.out + "; rerun the same command to continue");
      }
      throw;
    }
  });
}

}  // namespace imin_app
