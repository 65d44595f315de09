// The experiment's grid and tables: the plan's runs (keys unique, seeds and budgets as asked), the summaries of
// table_json (mean, sample standard deviation, seeds, wall time), and the committed results: every table in
// results/ is what its JSON makes, every "mean ± std" cell agrees with the JSON, and docs/RESULTS.md quotes the
// committed tables exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "commands/experiment/experiment_plan.hpp"
#include "commands/experiment/experiment_tables.hpp"

namespace imin_app::experiment {
namespace {

using GridRun = Run;  // testing::Test has a member named Run

std::string read_source_file(const std::string& relative) {
  std::ifstream in(std::string(IMIN_SOURCE_DIR) + "/" + relative, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

PlanOptions full_plan() {
  PlanOptions plan;
  plan.scenarios = {"ring", "intersection", "la_1x4", "hangzhou_4x4"};
  plan.methods = table2_methods();
  plan.two_step_scenarios = {"ring", "intersection"};
  plan.sparsity_scenarios = {"ring", "intersection", "la_1x4", "hangzhou_4x4"};
  plan.sparsity_rates_percent = {2, 20, 40, 60, 80, 100};
  plan.seeds = 5;
  plan.sparsity_seeds = 5;
  return plan;
}

TEST(ExperimentPlan, TheFullGridHasEveryRunOnceWithItsSeedsAndExperts) {
  const std::vector<GridRun> runs = plan_runs(full_plan());
  // Table 2: 4 datasets x (5 methods x 5 seeds + the oracle) and the DESIGN rows of 5 seeds where a method's
  // chosen settings depart from DESIGN's (GAIL, ImIn-GAIL and BC on all four, CFM-RS on all but LA: 15 rows);
  // Table 3: 2 x 3 methods x 2 variants x 5; sparsity: 4 x 6 rates x 5 seeds (the paper's budgets, issue 30).
  EXPECT_EQ(runs.size(), 4u * 26u + 15u * 5u + 60u + 120u);
  std::set<std::string> keys;
  for (const GridRun& r : runs) EXPECT_TRUE(keys.insert(r.key()).second) << r.key();
  EXPECT_TRUE(keys.count("table2-hangzhou_4x4-imin-gail-seed5"));
  EXPECT_TRUE(keys.count("table2-ring-cfm-rs-design-settings-seed3"));
  EXPECT_FALSE(keys.count("table2-la_1x4-cfm-rs-design-settings-seed1"));
  EXPECT_TRUE(keys.count("table2-hangzhou_4x4-gail-design-settings-seed5"));
  EXPECT_FALSE(keys.count("table2-ring-gail-design-settings-seed6"));
  EXPECT_TRUE(keys.count("table2-la_1x4-oracle"));
  EXPECT_TRUE(keys.count("table3-intersection-gail-two-step-linear-seed1"));
  EXPECT_TRUE(keys.count("sparsity-hangzhou_4x4-imin-gail-rate2-seed5"));
  EXPECT_FALSE(keys.count("sparsity-ring-imin-gail-rate2-seed6"));
  // Experts: the four datasets and the 24 sampled ones.
  EXPECT_EQ(plan_experts(runs).size(), 28u);
  // Only the seed-1 runs of the case study's dataset write tracks, and not those of a DESIGN row (whose method is
  // the same: the figure keeps one track per method).
  for (const GridRun& r : runs) {
    EXPECT_EQ(r.tracks, r.table == "table2" && r.seed == 1 && r.expert.dataset->name == "ring" && r.variant.empty())
        << r.key();
  }
}

TEST(ExperimentPlan, EachRunsCommandsCarryItsDatasetMethodAndBudget) {
  Budget budget;
  budget.gail_iterations = 7;
  budget.large_gail_iterations = 3;
  budget.given.insert(learner::ExperimentBudget::adversarial);  // given: the datasets' tuned counts yield to it
  GridRun run;
  run.table = "sparsity";
  run.expert = {find_dataset("intersection"), 20};
  run.method = "imin-gail";
  run.kind = learner::find_method("imin-gail");
  run.seed = 2;
  const std::vector<std::string> train = train_arguments(run, budget, "runs/x", "experts/y");
  const std::string joined = [&] {
    std::string s;
    for (const std::string& a : train) s += a + " ";
    return s;
  }();
  EXPECT_NE(joined.find("--method imin-gail --scenario intersection "), std::string::npos) << joined;
  EXPECT_NE(joined.find("--seed 2 "), std::string::npos) << joined;
  EXPECT_NE(joined.find("--iterations 7 "), std::string::npos) << joined;
  EXPECT_NE(joined.find("--cameras rate:0.2 "), std::string::npos) << joined;
  // The strict protocol's traffic rule for the policy, in training and in evaluation alike.
  EXPECT_NE(joined.find("--policy-stop-lines "), std::string::npos) << joined;
  const std::vector<std::string> evaluated = eval_arguments(run, "runs/x", "experts/y");
  EXPECT_NE(std::find(evaluated.begin(), evaluated.end(), "--policy-stop-lines"), evaluated.end());
  Dataset free_intersection = *find_dataset("intersection");
  free_intersection.policy_stop_lines = false;
  GridRun free_run = run;
  free_run.expert.dataset = &free_intersection;
  const std::vector<std::string> free_train = train_arguments(free_run, budget, "runs/x", "experts/y");
  const std::vector<std::string> free_eval = eval_arguments(free_run, "runs/x", "experts/y");
  EXPECT_EQ(std::find(free_train.begin(), free_train.end(), "--policy-stop-lines"), free_train.end());
  EXPECT_EQ(std::find(free_eval.begin(), free_eval.end(), "--policy-stop-lines"), free_eval.end());
  run.expert = {find_dataset("hangzhou_4x4"), 0};
  const std::vector<std::string> hz = train_arguments(run, budget, "runs/x", "experts/y");
  EXPECT_NE(std::find(hz.begin(), hz.end(), "2019"), hz.end());
  EXPECT_EQ(*(std::find(hz.begin(), hz.end(), "--iterations") + 1), "3");
  EXPECT_EQ(std::find(hz.begin(), hz.end(), "--cameras"), hz.end());
  run.method = "oracle";
  run.kind = nullptr;
  run.expert = {find_dataset("la_1x4"), 0};
  EXPECT_TRUE(train_arguments(run, budget, "runs/x", "experts/y").empty());
  const std::vector<std::string> eval = eval_arguments(run, "runs/x", "experts/y");
  EXPECT_NE(std::find(eval.begin(), eval.end(), "--expert-from-first-step"), eval.end());
  EXPECT_EQ(*(std::find(eval.begin(), eval.end(), "--driver") + 1), "cityflow");
}

// The paper's protocol (issue 28): its table has each method's row, the oracle and the top-speed policy; GAIL and
// ImIn-GAIL train as released (--protocol paper, no tuned settings, no stop-line rule), BC and CFM exactly as in
// Table 2; every evaluation is --protocol paper over the dataset's released episode; and the strict grid is the same
// runs as without it.
TEST(ExperimentPlan, ThePaperProtocolAddsItsTableAndKeepsTheStrictRunsAsTheyAre) {
  PlanOptions strict = full_plan();
  PlanOptions both = strict;
  both.paper = true;
  PlanOptions paper_only = both;
  paper_only.strict = false;
  const std::vector<GridRun> s = plan_runs(strict), b = plan_runs(both), p = plan_runs(paper_only);
  std::vector<std::string> strict_keys, both_strict_keys;
  for (const GridRun& r : s) strict_keys.push_back(r.key());
  for (const GridRun& r : b) {
    if (r.table != kPaperTable) both_strict_keys.push_back(r.key());
  }
  EXPECT_EQ(both_strict_keys, strict_keys);
  // 4 datasets x (5 methods x 5 seeds + the oracle + top speed).
  ASSERT_EQ(p.size(), 4u * (5u * 5u + 2u));
  Budget budget;
  const auto joined = [](const std::vector<std::string>& args) {
    std::string out;
    for (const std::string& a : args) out += a + " ";
    return out;
  };
  std::size_t top = 0;
  for (const GridRun& r : p) {
    EXPECT_EQ(r.table, kPaperTable);
    const std::string folder = "runs/" + r.key();
    const std::string train = joined(train_arguments(r, budget, folder, r.expert.folder()));
    const std::string eval = joined(eval_arguments(r, folder, r.expert.folder()));
    EXPECT_NE(eval.find("--protocol paper --episode " + std::to_string(r.expert.dataset->released_episode_s) + " "),
              std::string::npos)
        << eval;
    EXPECT_EQ(eval.find("--policy-stop-lines"), std::string::npos) << eval;
    if (r.method == kTopSpeed) {
      ++top;
      EXPECT_TRUE(train.empty());
      EXPECT_NE(eval.find("--top-speed"), std::string::npos);
    } else if (r.method == "gail" || r.method == "imin-gail") {
      EXPECT_NE(train.find("--iterations 30 --protocol paper --curve-every 1 --curve-episode " +
                           std::to_string(r.expert.dataset->released_episode_s) + " "),
                std::string::npos)
          << train;
      EXPECT_NE(train.find("--out " + folder + "/model.imn"), std::string::npos) << train;
      EXPECT_EQ(train.find("--discriminator-epochs"), std::string::npos) << train;
      EXPECT_EQ(train.find("--policy-stop-lines"), std::string::npos) << train;
    } else if (r.method != "oracle") {  // Table 2's training, with the released test of each epoch or draw
      GridRun same = r;
      same.table = "table2";
      std::string expected = joined(train_arguments(same, budget, folder, r.expert.folder()));
      const std::string curve = "--protocol paper --curve-every 1 --curve-episode " +
                                std::to_string(r.expert.dataset->released_episode_s) + " " +
                                (r.expert.dataset->from_first_step ? "--expert-from-first-step " : "");
      expected.insert(expected.find("--out "), curve);
      EXPECT_EQ(train, expected);
    }
  }
  EXPECT_EQ(top, 4u);
  EXPECT_EQ(find_dataset("la_1x4")->released_episode_s, 300);
  EXPECT_EQ(find_dataset("ring")->released_episode_s, 500);
}

TEST(ExperimentPlan, AMethodTunedAwayFromDesignGetsADesignSettingsRowThatGivesDesignsValues) {
  // A table in which GAIL's defaults were tuned: its learning rate (DESIGN 1e-3) and a flag (DESIGN off).
  learner::MethodTable table = learner::builtin_methods();
  for (learner::MethodKind& kind : table) {
    if (kind.name != "gail") continue;
    kind.design_title = "GAIL, DESIGN settings";
    for (learner::MethodOption& o : kind.options) {
      if (o.name == "discriminator-lr") o.fallback = 1e-4, o.design = 1e-3;
      if (o.name == "sighted-rewards") o.fallback = 1.0, o.design = 0.0;
      if (o.name == "discriminator-epochs") o.design = o.fallback;  // the same as DESIGN's: not given
    }
  }
  const std::vector<std::string> rows = table2_methods(table);
  const auto gail = std::find(rows.begin(), rows.end(), "gail");
  ASSERT_NE(gail, rows.end());
  EXPECT_EQ(*(gail + 1), "gail-design-settings");
  // Every DESIGN row follows its method's row, and a method neither the table nor a dataset moves has none.
  for (auto r = rows.begin() + 1; r != rows.end(); ++r) {
    const std::size_t at = r->find("-design-settings");
    if (at != std::string::npos) {
      EXPECT_EQ(*(r - 1), r->substr(0, at)) << *r;
    }
  }
  EXPECT_EQ(std::count(rows.begin(), rows.end(), "cfm-ts-design-settings"), 0);
  PlanOptions plan;
  plan.scenarios = {"ring"};
  plan.methods = {"gail", "gail-design-settings"};
  plan.seeds = 2;
  plan.table = &table;
  std::vector<GridRun> runs = plan_runs(plan);
  ASSERT_EQ(runs.size(), 4u);
  // The ring as it would be without its own chosen settings: only the table's departures count.
  Dataset plain_ring = *find_dataset("ring");
  plain_ring.tuned_flags.clear();
  plain_ring.tuned_iterations.clear();
  for (GridRun& r : runs) r.expert.dataset = &plain_ring;
  EXPECT_EQ(runs[2].key(), "table2-ring-gail-design-settings-seed1");
  EXPECT_EQ(row_name(runs[2]), "gail-design-settings");
  const std::vector<std::string> tuned = train_arguments(runs[0], Budget{}, "runs/x", "experts/y");
  const std::vector<std::string> design = train_arguments(runs[2], Budget{}, "runs/x", "experts/y");
  EXPECT_EQ(std::find(tuned.begin(), tuned.end(), "--discriminator-lr"), tuned.end());
  const auto lr = std::find(design.begin(), design.end(), "--discriminator-lr");
  ASSERT_NE(lr, design.end());
  EXPECT_EQ(*(lr + 1), "0.001");
  EXPECT_NE(std::find(design.begin(), design.end(), "--sighted-rewards=false"), design.end());
  EXPECT_EQ(std::find(design.begin(), design.end(), "--discriminator-epochs"), design.end());
  // A dataset's own tuned flags go to every run of the method on it but the DESIGN row, which undoes them.
  Dataset tuned_ring = plain_ring;
  tuned_ring.tuned_flags["gail"] = {"--discriminator-epochs", "1", "--observation-matched"};
  GridRun on_tuned = runs[0], design_on_tuned = runs[2];
  on_tuned.expert.dataset = design_on_tuned.expert.dataset = &tuned_ring;
  const std::vector<std::string> t = train_arguments(on_tuned, Budget{}, "runs/x", "experts/y");
  const std::vector<std::string> u = train_arguments(design_on_tuned, Budget{}, "runs/x", "experts/y");
  EXPECT_EQ(*(std::find(t.begin(), t.end(), "--discriminator-epochs") + 1), "1");
  EXPECT_NE(std::find(t.begin(), t.end(), "--observation-matched"), t.end());
  EXPECT_EQ(*(std::find(u.begin(), u.end(), "--discriminator-epochs") + 1), "10");
  EXPECT_NE(std::find(u.begin(), u.end(), "--observation-matched=false"), u.end());
  EXPECT_EQ(std::find(u.begin(), u.end(), "--observation-matched"), u.end());
  // The chosen settings as the experiment prints them: the table's departures from DESIGN, then the dataset's.
  const learner::MethodKind& tuned_gail = *learner::find_method("gail", table);
  EXPECT_EQ(tuned_arguments(tuned_gail, tuned_ring, Budget{}),
            (std::vector<std::string>{"--discriminator-lr 1e-04", "--sighted-rewards", "--discriminator-epochs 1",
                                      "--observation-matched"}));
  // A tuned budget replaces the budget's count but not in the DESIGN row, nor where the budget was given.
  tuned_ring.tuned_iterations["gail"] = 15;
  const auto iterations_of = [](const std::vector<std::string>& args) {
    return *(std::find(args.begin(), args.end(), "--iterations") + 1);
  };
  EXPECT_EQ(iterations_of(train_arguments(on_tuned, Budget{}, "runs/x", "experts/y")), "15");
  EXPECT_EQ(iterations_of(train_arguments(design_on_tuned, Budget{}, "runs/x", "experts/y")), "50");
  EXPECT_EQ(tuned_arguments(tuned_gail, tuned_ring, Budget{}).front(), "--iterations 15");
  Budget given;
  given.gail_iterations = 7;
  given.given.insert(learner::ExperimentBudget::adversarial);
  EXPECT_EQ(iterations_of(train_arguments(on_tuned, given, "runs/x", "experts/y")), "7");
  EXPECT_NE(tuned_arguments(tuned_gail, tuned_ring, given).front(), "--iterations 15");
  Budget large_given;
  large_given.large_given = true;
  EXPECT_EQ(iterations_of(train_arguments(on_tuned, large_given, "runs/x", "experts/y")), "15")
      << "--large-iterations is Hangzhou's only";
  // The DESIGN row is left out on a dataset where the method trains with DESIGN's settings anyway, and has
  // design_seeds seeds where it runs.
  PlanOptions builtin = plan;
  builtin.table = &learner::builtin_methods();
  builtin.methods = {"bc", "bc-design-settings", "gail", "gail-design-settings"};
  builtin.scenarios = {"la_1x4"};
  builtin.seeds = 5;
  builtin.design_seeds = 2;
  const std::vector<GridRun> on_la = plan_runs(builtin);
  const auto count_of = [&](const std::string& row) {
    return std::count_if(on_la.begin(), on_la.end(), [&](const GridRun& r) { return row_name(r) == row; });
  };
  EXPECT_EQ(count_of("bc"), 5);
  EXPECT_EQ(count_of("gail"), 5);
  const Dataset& la = *find_dataset("la_1x4");
  for (const char* method : {"bc", "gail"}) {
    const bool departs = la.tuned_flags.count(method) > 0 || la.tuned_iterations.count(method) > 0 ||
                         !learner::design_settings(*learner::find_method(method)).empty();
    EXPECT_EQ(count_of(std::string(method) + "-design-settings"), departs ? 2 : 0) << method;
  }
  // The built-in table's defaults are DESIGN's until the tuned ones are frozen into it.
  for (const learner::MethodKind& kind : learner::builtin_methods()) {
    if (learner::design_settings(kind).empty()) continue;
    EXPECT_FALSE(kind.design_title.empty()) << kind.name;
  }
}

TEST(ExperimentTables, SummariesAreMeanSampleStdAndTheSeedsInOrder) {
  std::vector<RunResult> results;
  for (int seed = 1; seed <= 3; ++seed) {
    RunResult r;
    r.run.table = "table2";
    r.run.expert = {find_dataset("ring"), 0};
    r.run.method = "gail";
    r.run.seed = seed;
    r.rmse_pos_km = seed;  // 1, 2, 3: mean 2, sample std 1
    r.rmse_time_s = 10.0;
    r.train_seconds = 1.5;
    r.eval_seconds = 0.5;
    results.push_back(r);
  }
  const nlohmann::json t = table_json(results, "table2");
  EXPECT_DOUBLE_EQ(t["ring"]["gail"]["rmse_pos_km"]["mean"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(t["ring"]["gail"]["rmse_pos_km"]["std"].get<double>(), 1.0);
  EXPECT_EQ(t["ring"]["gail"]["rmse_pos_km"]["seeds"], nlohmann::json::array({1.0, 2.0, 3.0}));
  EXPECT_DOUBLE_EQ(t["ring"]["gail"]["rmse_time_s"]["std"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(t["ring"]["gail"]["wall_seconds"].get<double>(), 6.0);
  EXPECT_TRUE(table_json(results, "table3").empty());
  EXPECT_NE(table2_markdown(t).find("| GAIL | 10.000 ± 0.000 | 2.000 ± 1.000 |\n| GAIL, paper | 42.061 | 0.023 |"),
            std::string::npos)
      << table2_markdown(t);
}

TEST(ExperimentTables, PairedDifferencesAreOverCommonSeedsWithAStudentTInterval) {
  nlohmann::json t2;
  const auto row = [](std::vector<double> seeds) {
    return nlohmann::json{{"rmse_pos_km", {{"mean", 0.0}, {"std", 0.0}, {"seeds", seeds}}}};
  };
  t2["ring"]["imin-gail"] = row({1.0, 2.0, 3.0});
  t2["ring"]["bc"] = row({0.5, 1.0, 2.5});
  t2["ring"]["gail"] = row({2.0, 2.0, 2.0, 9.0});  // a fourth seed ImIn-GAIL does not have: left out
  t2["ring"]["oracle"] = row({0.0});
  const nlohmann::json p = paired_json(t2);
  // differences 0.5, 1.0, 0.5: mean 2/3, sample std 0.288675, t(2) 4.303: half width 0.717166
  const auto find = [&](const std::string& a, const std::string& b) {
    for (const nlohmann::json& pair : p["ring"]) {
      if (pair["row"] == a && pair["minus"] == b) return pair;
    }
    return nlohmann::json();
  };
  const nlohmann::json vs_bc = find("imin-gail", "bc");
  EXPECT_NEAR(vs_bc["mean"].get<double>(), 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(vs_bc["low"].get<double>(), 2.0 / 3.0 - 4.303 * 0.28867513459481287 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(vs_bc["high"].get<double>(), 2.0 / 3.0 + 4.303 * 0.28867513459481287 / std::sqrt(3.0), 1e-12);
  ASSERT_TRUE(find("imin-gail", "gail").is_object());
  EXPECT_EQ(find("imin-gail", "gail")["n"].get<int>(), 3);
  EXPECT_EQ(find("imin-gail", "gail")["seeds"], nlohmann::json::array({-1.0, 0.0, 1.0}));
  EXPECT_TRUE(find("gail", "bc").is_object());
  EXPECT_TRUE(find("gail", "imin-gail").is_null());
  EXPECT_TRUE(find("imin-gail", "oracle").is_null());
  EXPECT_EQ(p["ring"].size(), 3u);
  const std::string md = paired_markdown(p);
  EXPECT_NE(md.find("| Ring | ImIn-GAIL − BC | 3 | 0.667 | [-0.050, 1.384] | no |"), std::string::npos) << md;
}

// The committed results (results/, made by one `imin experiment` run) and docs/RESULTS.md, which quotes them.
TEST(ExperimentTables, TheReleasedSelectionIsTheSmallestCurveOfTheLogAndPaperMetricsAreRequired) {
  nlohmann::json record = nlohmann::json::object();
  add_released_selection(
      "method gail\niteration 1 return 2 curve_rmse_pos_km 0.3 curve_rmse_time_s 9\n"
      "iteration 2 return 3 curve_rmse_pos_km 0.1 curve_rmse_time_s 9\n"
      "iteration 3 return 4 curve_rmse_pos_km 0.2\n",
      &record);
  EXPECT_EQ(record["selected_rmse_pos_km"].get<double>(), 0.1);
  EXPECT_EQ(record["selected_iteration"].get<double>(), 2.0);
  nlohmann::json none = nlohmann::json::object();
  add_released_selection("method bc\nepoch 1 loss 0.5\n", &none);
  EXPECT_TRUE(none.empty());
  // An eval.json of the paper's protocol without its nested strict metrics is refused by name.
  nlohmann::json eval = {{"rmse_time_sparse_s", 1.0},
                         {"rmse_pos_sparse_km", 1.0},
                         {"rmse_pos_roads_in_m", 1.0},
                         {"span", {{"rmse_pos_km", 1.0}, {"rmse_time_s", 1.0}, {"rmse_time_sparse_s", 1.0}}}};
  nlohmann::json out;
  try {
    add_paper_metrics(eval, "runs/x/eval.json", &out);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "runs/x/eval.json: field strict.rmse_pos_km: expected a number");
  }
}

TEST(CommittedResults, TheTablesAreTheirJsonAndResultsMdQuotesThem) {
  const std::string docs = read_source_file("docs/RESULTS.md");
  ASSERT_FALSE(docs.empty()) << "docs/RESULTS.md";
  const auto json_of = [](const std::string& name) {
    const std::string text = read_source_file("results/" + name);
    EXPECT_FALSE(text.empty()) << "results/" << name;
    return nlohmann::json::parse(text.empty() ? "{}" : text);
  };
  const nlohmann::json t1 = json_of("table1.json"), t2 = json_of("table2.json"), t3 = json_of("table3.json"),
                       sp = json_of("sparsity.json");
  const std::vector<std::pair<std::string, std::string>> tables = {
      {"table1.md", table1_markdown(t1)},
      {"table2.md", table2_markdown(t2)},
      {"table3.md", table3_markdown(t3, t2)},
      {"sparsity.md", sparsity_markdown(sp)},
      {"paired.md", paired_markdown(paired_json(t2))},
      {"timing.md", timing_markdown(t2, t3, sp, json_of("experiment.json"))},
      // Table 2 under the paper's protocol (issue 28), beside the strict Table 2.
      {"table2-paper.md", paper_protocol_markdown(json_of("table2-paper.json"), t2)}};
  for (const auto& [name, made] : tables) {
    const std::string committed = read_source_file("results/" + name);
    EXPECT_EQ(committed, made) << "results/" << name << " is not what its JSON makes";
    const std::string begin = "<!-- results/" + name + " -->\n", end = "<!-- end results/" + name + " -->";
    const std::size_t at = docs.find(begin);
    ASSERT_NE(at, std::string::npos) << "docs/RESULTS.md does not quote results/" << name;
    const std::size_t stop = docs.find(end, at);
    ASSERT_NE(stop, std::string::npos) << "docs/RESULTS.md: no end marker for results/" << name;
    EXPECT_EQ(docs.substr(at + begin.size(), stop - at - begin.size()), committed)
        << "docs/RESULTS.md quotes another results/" << name;
  }
  // Independently of the writer: every measured cell of Table 2 parses and is its JSON's mean and std.
  const std::string md = read_source_file("results/table2.md");
  std::size_t cells = 0;
  for (const Dataset& d : datasets()) {
    if (!t2.contains(d.name)) continue;
    for (const auto& [row, values] : t2[d.name].items()) {
      for (const char* metric : {"rmse_time_s", "rmse_pos_km", "rmse_speed_mps"}) {
        const double mean = values[metric]["mean"].get<double>(), std = values[metric]["std"].get<double>();
        char text[80];
        std::snprintf(text, sizeof text, "%.3f ± %.3f", mean, std);
        EXPECT_NE(md.find(text), std::string::npos) << d.name << " " << row << " " << metric << ": " << text;
        EXPECT_EQ(values[metric]["seeds"].size(), values["runs"].get<std::size_t>());
        ++cells;
      }
    }
  }
  EXPECT_GE(cells, 4u * 6u * 3u);  // the full run: 4 datasets x 6 rows x 3 metrics
  std::size_t parsed = 0;  // every "mean ± std" cell of the file (std::regex trips GCC 12's warnings under ASan)
  for (std::size_t at = md.find(" ± "); at != std::string::npos; at = md.find(" ± ", at + 1)) ++parsed;
  EXPECT_EQ(parsed, cells) << "cells in results/table2.md that are not in its JSON";
}

}  // namespace
}  // namespace imin_app::experiment
