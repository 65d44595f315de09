// The tables of `imin experiment`, from the runs' result.json files: Table 1 (the datasets), Table 2 (methods x
// datasets), Table 3 (two-step variants), the sparsity study and the wall times, each as JSON (one schema: dataset ->
// row -> metric -> {mean, std, seeds}), CSV and Markdown. The Markdown and CSV are made from the JSON alone, so
// that a committed table can be checked against its committed JSON.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands/experiment/experiment_experts.hpp"
#include "commands/experiment/experiment_plan.hpp"

namespace imin_app::experiment {

// The measured outcome of one run (its result.json).
struct RunResult {
  Run run;
  double rmse_time_s = 0.0, rmse_pos_km = 0.0, rmse_speed_mps = 0.0;
  double train_seconds = 0.0, eval_seconds = 0.0;
  std::map<std::string, double> paper;  // a run of the paper's protocol: the figures of paper_metrics()
};

// The figures a run of the paper's protocol reports beyond the three of every run: RMSE_time on sparse rows, RMSE_pos
// with road lengths in metres (as LA's roadnet_len.json), the released metrics over the expert's own span (the ring's
// 300 s), and the strict metrics of the same capped run.
const std::vector<std::string>& paper_metrics();

// The released selection of a run of the paper's protocol (its train.log's curve: every checkpoint tested as the
// released code tests it, on the test expert): "selected_rmse_pos_km", the smallest curve_rmse_pos_km, and
// "selected_iteration", into `record`; nothing when the log has no curve.
void add_released_selection(const std::string& train_log, nlohmann::json* record);

// The paper metrics of an `imin eval --protocol paper --json` object (its nested "span" and "strict" flattened to
// "span_..." and "strict_..."), into `record`; a missing field is refused naming it and `path`.
void add_paper_metrics(const nlohmann::json& eval, const std::string& path, nlohmann::json* record);

// result.json of a run, and back; from_json refuses a file whose fields are missing, naming the field.
nlohmann::json result_json(const RunResult& result, const std::vector<std::string>& train_command,
                           const std::vector<std::string>& eval_command);
RunResult result_from_json(const nlohmann::json& json, const Run& run, const std::string& path);

// The row name of a run in its table: the method, with its variant ("gail-two-step-linear") or rate ("20").
std::string row_name(const Run& run);

// {dataset: {row: {"rmse_time_s": {"mean", "std", "seeds": [...]}, "rmse_pos_km": ..., "rmse_speed_mps": ...,
// "wall_seconds": sum over the row's runs}}} for the runs of `table`, datasets and rows in plan order. std is the
// sample standard deviation (n - 1; 0 for one seed).
nlohmann::json table_json(const std::vector<RunResult>& results, const std::string& table);

// Table 1: {dataset: {"vehicles", "dense_points", "sparse_points", "sparse_vehicles", "dense_from", "sparse_from",
// "paper": {"vehicles", "dense_points", "sparse_points"}}}.
nlohmann::json table1_json(const std::vector<std::pair<const Dataset*, ExpertStats>>& experts);

// Markdown of each table, made from its JSON only.
std::string table1_markdown(const nlohmann::json& table1);
// The paired differences of RMSE_pos (km) over training seeds on each dataset of Table 2: ImIn-GAIL minus every
// other row and GAIL minus every row but ImIn-GAIL (oracle and the other methods' DESIGN rows aside), each pair over
// the seeds both rows have, as dataset -> [{row, minus, mean, std, seeds (the differences), n, low, high}] in the
// plan's row order, where [low, high] is the 95 % Student-t interval of the mean difference.
nlohmann::json paired_json(const nlohmann::json& table2);
std::string paired_markdown(const nlohmann::json& paired);
std::string table2_markdown(const nlohmann::json& table2);
std::string table3_markdown(const nlohmann::json& table3, const nlohmann::json& table2);
std::string sparsity_markdown(const nlohmann::json& sparsity);
// The run times of the strict tables, row by row (train + eval seconds summed over the row's runs), then the wall
// time of each invocation that `record` (experiment.json's content) lists.
std::string timing_markdown(const nlohmann::json& table2, const nlohmann::json& table3, const nlohmann::json& sparsity,
                            const nlohmann::json& record);
// Table 2 under the paper's protocol: its cells beside the paper's, the figures of paper_metrics(), and, cell by cell
// for RMSE_pos, the paper's number, ours under its protocol, ours under the strict one (from `table2`, when given)
// and their ratios.
std::string paper_protocol_markdown(const nlohmann::json& paper, const nlohmann::json& table2);

// One CSV of a table's JSON: dataset,row,metric,mean,std,n,seeds (seeds separated by ';').
std::string table_csv(const nlohmann::json& table);

// "0.123 ± 0.045" as the Markdown tables print a summary.
std::string mean_std_text(const nlohmann::json& summary);

}  // namespace imin_app::experiment
