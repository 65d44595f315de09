#include "commands/experiment/experiment_tables.hpp"

// GCC 12 reports string concatenations such as "| " + std::string(...) as overlapping memcpy at -O3 (a false
// positive, GCC bug 105329; with the precompiled headers as -Wstringop-overflow); the tables below are built from many
// of them.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#pragma GCC diagnostic ignored "-Wstringop-overflow"
#endif

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace imin_app::experiment {
namespace {

using nlohmann::json;

constexpr const char* kMetrics[] = {"rmse_time_s", "rmse_pos_km", "rmse_speed_mps"};

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

json summary_of(const std::vector<double>& values) {
  double mean = 0.0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  double sq = 0.0;
  for (double v : values) sq += (v - mean) * (v - mean);
  const double std = values.size() > 1 ? std::sqrt(sq / static_cast<double>(values.size() - 1)) : 0.0;
  return {{"mean", mean}, {"std", std}, {"seeds", values}};
}

// A row's name in the tables: the method's title (the oracle's description), with its two-step variant.
std::string label(const std::string& row) {
  if (row == "oracle") return "oracle (the expert's own model)";
  if (row == kTopSpeed) return "top speed (a constant policy)";
  for (const learner::MethodKind& kind : learner::builtin_methods()) {
    if (row == kind.name) return kind.title;
    if (row == kind.name + "-" + kDesignSettings) {
      return kind.design_title.empty() ? kind.title + ", DESIGN settings" : kind.design_title;
    }
    if (row.rfind(kind.name + "-two-step-", 0) == 0) {
      return kind.title + " (two-step, " + row.substr(kind.name.size() + 10) + ")";
    }
  }
  return row;
}

std::string dataset_label(const std::string& name) {
  const Dataset* d = find_dataset(name);
  return d != nullptr ? d->title : name;
}

// The paper's cell of `row` on `dataset` in `cells` (its Table 2 or Table 3), or null.
const PaperCell* paper_cell(const std::map<std::string, PaperCell>& cells, const std::string& row) {
  const auto found = cells.find(row);
  return found == cells.end() ? nullptr : &found->second;
}

std::vector<std::string> rows_in_order(const json& table) {
  std::vector<std::string> rows;
  for (const auto& [dataset, by_row] : table.items()) {
    for (const auto& [row, cells] : by_row.items()) {
      if (std::find(rows.begin(), rows.end(), row) == rows.end()) rows.push_back(row);
    }
  }
  return rows;
}

std::string cell(const json& table, const std::string& dataset, const std::string& row, const std::string& metric) {
  if (!table.contains(dataset) || !table[dataset].contains(row) || !table[dataset][row].contains(metric)) return "";
  return mean_std_text(table[dataset][row][metric]);
}

}  // namespace

std::string mean_std_text(const json& summary) {
  return fixed(summary.at("mean").get<double>(), 3) + " ± " + fixed(summary.at("std").get<double>(), 3);
}

std::string row_name(const Run& run) {
  if (run.table == "sparsity") return std::to_string(run.expert.rate_percent);
  return run.variant.empty() ? run.method : run.method + "-" + run.variant;
}

const std::vector<std::string>& paper_metrics() {
  static const std::vector<std::string> names = {"rmse_time_sparse_s", "rmse_pos_sparse_km", "rmse_pos_roads_in_m",
                                                 "span_rmse_pos_km",   "span_rmse_time_s",   "span_rmse_time_sparse_s",
                                                 "strict_rmse_pos_km", "strict_rmse_time_s", "strict_rmse_speed_mps"};
  return names;
}

void add_paper_metrics(const json& eval, const std::string& path, json* record) {
  const auto number = [&](const json& object, const std::string& field, const std::string& name) {
    if (!object.is_object() || !object.contains(field) || !object[field].is_number()) {
      throw std::runtime_error(path + ": field " + name + ": expected a number");
    }
    return object[field].get<double>();
  };
  const json none = json::object();
  for (const std::string& name : paper_metrics()) {
    for (const char* prefix : {"span_", "strict_"}) {
      const std::string p = prefix;
      if (name.rfind(p, 0) == 0) {
        const std::string nested = p.substr(0, p.size() - 1);
        (*record)[name] = number(eval.contains(nested) ? eval[nested] : none, name.substr(p.size()),
                                 nested + "." + name.substr(p.size()));
      }
    }
    if (!record->contains(name)) (*record)[name] = number(eval, name, name);
  }
}

void add_released_selection(const std::string& train_log, json* record) {
  std::istringstream in(train_log);
  double best = 0.0, best_iteration = 0.0;
  bool any = false;
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string unit, name;
    double iteration = 0.0;
    if (!(words >> unit >> iteration)) continue;
    for (std::string value; words >> name >> value;) {
      if (name != "curve_rmse_pos_km") continue;
      const double v = std::strtod(value.c_str(), nullptr);
      if (!any || v < best) best = v, best_iteration = iteration, any = true;
    }
  }
  if (!any) return;
  (*record)["selected_rmse_pos_km"] = best;
  (*record)["selected_iteration"] = best_iteration;
}

json result_json(const RunResult& r, const std::vector<std::string>& train_command,
                 const std::vector<std::string>& eval_command) {
  if (r.run.table == kPaperTable) {
    json out = {{"key", r.run.key()},
                {"table", r.run.table},
                {"protocol", "paper"},
                {"dataset", r.run.expert.dataset->name},
                {"method", r.run.method},
                {"seed", r.run.seed},
                {"rmse_time_s", r.rmse_time_s},
                {"rmse_pos_km", r.rmse_pos_km},
                {"rmse_speed_mps", r.rmse_speed_mps},
                {"train_seconds", r.train_seconds},
                {"eval_seconds", r.eval_seconds},
                {"train_command", train_command},
                {"eval_command", eval_command}};
    for (const auto& [name, value] : r.paper) out[name] = value;
    return out;
  }
  return {{"key", r.run.key()},
          {"table", r.run.table},
          {"dataset", r.run.expert.dataset->name},
          {"method", r.run.method},
          {"variant", r.run.variant},
          {"rate_percent", r.run.expert.rate_percent},
          {"seed", r.run.seed},
          {"rmse_time_s", r.rmse_time_s},
          {"rmse_pos_km", r.rmse_pos_km},
          {"rmse_speed_mps", r.rmse_speed_mps},
          {"train_seconds", r.train_seconds},
          {"eval_seconds", r.eval_seconds},
          {"train_command", train_command},
          {"eval_command", eval_command}};
}

RunResult result_from_json(const json& j, const Run& run, const std::string& path) {
  RunResult r;
  r.run = run;
  const auto get = [&](const char* field) {
    if (!j.contains(field) || !j[field].is_number()) {
      throw std::runtime_error(path + ": field " + field + ": expected a number");
    }
    return j[field].get<double>();
  };
  r.rmse_time_s = get("rmse_time_s");
  r.rmse_pos_km = get("rmse_pos_km");
  r.rmse_speed_mps = get("rmse_speed_mps");
  r.train_seconds = get("train_seconds");
  r.eval_seconds = get("eval_seconds");
  if (run.table == kPaperTable) {
    for (const std::string& name : paper_metrics()) r.paper[name] = get(name.c_str());
    for (const char* name : {"selected_rmse_pos_km", "selected_iteration"}) {
      if (j.contains(name)) r.paper[name] = get(name);
    }
  }
  return r;
}

json table_json(const std::vector<RunResult>& results, const std::string& table) {
  // Datasets and rows keep the plan's order; nlohmann's ordered_json is not used by the other files, so the order
  // is rebuilt by the Markdown writers from the plan's fixed dataset and row orders instead.
  json out = json::object();
  std::map<std::pair<std::string, std::string>, std::vector<const RunResult*>> groups;
  std::vector<std::pair<std::string, std::string>> order;
  for (const RunResult& r : results) {
    if (r.run.table != table) continue;
    const auto key = std::make_pair(r.run.expert.dataset->name, row_name(r.run));
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(&r);
  }
  for (const auto& key : order) {
    const auto& runs = groups[key];
    json row = json::object();
    double wall = 0.0;
    for (const char* metric : kMetrics) {
      std::vector<double> values;
      for (const RunResult* r : runs) {
        values.push_back(metric == kMetrics[0]   ? r->rmse_time_s
                         : metric == kMetrics[1] ? r->rmse_pos_km
                                                 : r->rmse_speed_mps);
      }
      row[metric] = summary_of(values);
    }
    if (table == kPaperTable) {
      std::vector<std::string> metrics = paper_metrics();
      bool selected = true;  // the released selection, where every run of the row has one
      for (const RunResult* r : runs) selected = selected && r->paper.count("selected_rmse_pos_km") > 0;
      if (selected) metrics.insert(metrics.end(), {"selected_rmse_pos_km", "selected_iteration"});
      for (const std::string& metric : metrics) {
        std::vector<double> values;
        for (const RunResult* r : runs) values.push_back(r->paper.at(metric));
        row[metric] = summary_of(values);
      }
    }
    for (const RunResult* r : runs) wall += r->train_seconds + r->eval_seconds;
    row["wall_seconds"] = wall;
    row["runs"] = runs.size();
    out[key.first][key.second] = row;
  }
  return out;
}

json table1_json(const std::vector<std::pair<const Dataset*, ExpertStats>>& experts) {
  json out = json::object();
  for (const auto& [d, s] : experts) {
    out[d->name] = {{"vehicles", s.vehicles},
                    {"dense_points", s.dense_points},
                    {"sparse_points", s.sparse_points},
                    {"sparse_vehicles", s.sparse_vehicles},
                    {"collision_interventions", s.collision_interventions},
                    {"dense_from", s.dense_from},
                    {"sparse_from", s.sparse_from},
                    {"paper",
                     {{"vehicles", d->paper_vehicles},
                      {"dense_points", d->paper_dense_points},
                      {"sparse_points", d->paper_sparse_points}}}};
  }
  return out;
}

// JSON objects keep their keys sorted; the tables list datasets in the paper's order and rows in the plan's.
namespace {

std::vector<std::string> datasets_in_order(const json& table) {
  std::vector<std::string> out;
  for (const Dataset& d : datasets()) {
    if (table.contains(d.name)) out.push_back(d.name);
  }
  return out;
}

std::vector<std::string> rows_in_plan_order(const json& table) {
  std::vector<std::string> present = rows_in_order(table);
  std::vector<std::string> order;
  for (const std::string& m : table2_methods()) {
    for (const std::string& suffix :
         {std::string(), std::string("-two-step-interpolator"), std::string("-two-step-linear")}) {
      if (std::find(present.begin(), present.end(), m + suffix) != present.end()) order.push_back(m + suffix);
    }
  }
  std::vector<std::string> rates;  // the sparsity study's rows: its rates, in number order after the methods
  for (const std::string& r : present) {
    if (std::find(order.begin(), order.end(), r) == order.end()) rates.push_back(r);
  }
  std::sort(rates.begin(), rates.end(), [](const std::string& a, const std::string& b) {
    return std::strtol(a.c_str(), nullptr, 10) < std::strtol(b.c_str(), nullptr, 10);
  });
  order.insert(order.end(), rates.begin(), rates.end());
  return order;
}

std::string header_for(const std::vector<std::string>& names, const std::vector<std::string>& columns,
                       const std::string& first) {
  std::string head = "| " + first + " |", rule = "|---|";
  for (const std::string& d : names) {
    for (const std::string& c : columns) {
      head += " " + dataset_label(d) + " " + c + " |";
      rule += "---:|";
    }
  }
  return head + "\n" + rule + "\n";
}

}  // namespace

std::string table1_markdown(const json& table1) {
  std::string out =
      "| dataset | vehicles (ours / paper) | dense points (ours / paper) | sparse points (ours / paper) |"
      " sparse vehicles | collision-guard interventions |\n|---|---:|---:|---:|---:|---:|\n";
  for (const std::string& d : datasets_in_order(table1)) {
    const json& t = table1[d];
    out += "| " + dataset_label(d) + " | " + std::to_string(t["vehicles"].get<std::size_t>()) + " / " +
           std::to_string(t["paper"]["vehicles"].get<std::size_t>()) + " | " +
           std::to_string(t["dense_points"].get<std::size_t>()) + " / " +
           std::to_string(t["paper"]["dense_points"].get<std::size_t>()) + " | " +
           std::to_string(t["sparse_points"].get<std::size_t>()) + " / " +
           std::to_string(t["paper"]["sparse_points"].get<std::size_t>()) + " | " +
           std::to_string(t["sparse_vehicles"].get<std::size_t>()) + " | " +
           std::to_string(t["collision_interventions"].get<std::size_t>()) + " |\n";
  }
  return out;
}

namespace {

// Each row's RMSE_time and RMSE_pos per dataset, followed by the paper's Table 2 cells of the row where it has any:
// Table 2's layout, under either protocol.
std::string rows_beside_paper(const json& table, const std::string& first) {
  const std::vector<std::string> names = datasets_in_order(table);
  std::string out = header_for(names, {"time (s)", "pos (km)"}, first);
  for (const std::string& row : rows_in_plan_order(table)) {
    out += "| " + label(row) + " |";
    for (const std::string& d : names) {
      out += " " + cell(table, d, row, "rmse_time_s") + " | " + cell(table, d, row, "rmse_pos_km") + " |";
    }
    out += "\n";
    bool any = false;
    for (const std::string& d : names) any = any || paper_cell(find_dataset(d)->paper_table2, row) != nullptr;
    if (!any) continue;
    out += "| " + label(row) + ", paper |";
    for (const std::string& d : names) {
      const PaperCell* p = paper_cell(find_dataset(d)->paper_table2, row);
      out += p != nullptr ? " " + fixed(p->time_s, 3) + " | " + fixed(p->pos_km, 3) + " |" : " | |";
    }
    out += "\n";
  }
  return out;
}

}  // namespace

std::string table2_markdown(const json& table2) {
  const std::vector<std::string> names = datasets_in_order(table2);
  std::string out = rows_beside_paper(table2, "method");
  out += "\nRMSE of speed (m/s):\n\n" + header_for(names, {"speed (m/s)"}, "method");
  for (const std::string& row : rows_in_plan_order(table2)) {
    out += "| " + label(row) + " |";
    for (const std::string& d : names) out += " " + cell(table2, d, row, "rmse_speed_mps") + " |";
    out += "\n";
  }
  return out;
}

namespace {

double student_t_975(std::size_t degrees) {
  // The two-sided 95 % quantile of Student's t with `degrees` degrees of freedom (1-30; the normal's beyond).
  static constexpr double kQuantile[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                         2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                         2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (degrees == 0) return std::nan("");
  return degrees <= 30 ? kQuantile[degrees - 1] : 1.960;
}

json paired_difference(const json& a, const json& b) {
  const json& x = a.at("seeds");
  const json& y = b.at("seeds");
  const std::size_t n = std::min(x.size(), y.size());  // seeds 1..n of both (a table's seeds are in order)
  std::vector<double> d(n);
  for (std::size_t k = 0; k < n; ++k) d[k] = x[k].get<double>() - y[k].get<double>();
  json out = summary_of(d);
  const double half =
      n > 1 ? student_t_975(n - 1) * out["std"].get<double>() / std::sqrt(static_cast<double>(n)) : std::nan("");
  out["low"] = out["mean"].get<double>() - half;
  out["high"] = out["mean"].get<double>() + half;
  out["n"] = n;
  return out;
}

}  // namespace

json paired_json(const json& table2) {
  json out = json::object();
  for (const std::string& d : datasets_in_order(table2)) {
    for (const char* learned : {"imin-gail", "gail"}) {
      if (!table2[d].contains(learned)) continue;
      for (const std::string& other : rows_in_plan_order(table2)) {
        if (other == learned || other == "oracle" || !table2[d].contains(other)) continue;
        if (other.find(kDesignSettings) != std::string::npos && other.rfind(learned, 0) != 0) continue;
        if (std::string(learned) == "gail" && other == "imin-gail") continue;  // the other way round above
        json pair = paired_difference(table2[d][learned]["rmse_pos_km"], table2[d][other]["rmse_pos_km"]);
        pair["row"] = learned;
        pair["minus"] = other;
        out[d].push_back(pair);
      }
    }
  }
  return out;
}

std::string paired_markdown(const json& paired) {
  std::string out =
      "| dataset | RMSE_pos difference | seeds | mean (km) | 95 % interval (km) | lower in every seed |\n"
      "|---|---|---:|---:|---|---|\n";
  for (const std::string& d : datasets_in_order(paired)) {
    for (const json& s : paired[d]) {
      const std::string a = s["row"].get<std::string>(), b = s["minus"].get<std::string>();
      bool every = true;
      for (const json& v : s["seeds"]) every = every && v.get<double>() < 0.0;
      out += "| " + dataset_label(d) + " | " + label(a) + " − " + label(b) + " | " + std::to_string(s["n"].get<int>()) +
             " | " + fixed(s["mean"].get<double>(), 3) + " | " +
             (s["n"].get<int>() > 1
                  ? "[" + fixed(s["low"].get<double>(), 3) + ", " + fixed(s["high"].get<double>(), 3) + "]"
                  : "-") +
             " | " + (every ? "yes" : "no") + " |\n";
    }
  }
  return out;
}

std::string table3_markdown(const json& table3, const json& table2) {
  // The two-step rows beside their one-step rows of Table 2 and ImIn-GAIL's.
  json merged = table3;
  for (const auto& [d, rows] : table3.items()) {
    if (!table2.contains(d)) continue;
    for (const auto& [row, cells] : table2[d].items()) {
      if (row != "oracle" && row != "cfm-ts") merged[d][row] = cells;
    }
  }
  const std::vector<std::string> names = datasets_in_order(merged);
  std::string out = header_for(names, {"time (s)", "pos (km)"}, "method");
  for (const std::string& row : rows_in_plan_order(merged)) {
    out += "| " + label(row) + " |";
    for (const std::string& d : names) {
      out += " " + cell(merged, d, row, "rmse_time_s") + " | " + cell(merged, d, row, "rmse_pos_km") + " |";
    }
    out += "\n";
    // The paper's row beside ours: its Table 2 row for a one-step method (its Table 3 leaves BC out), its Table 3
    // row for a two-step variant.
    const auto paper = [&](const std::string& d) {
      const Dataset* dataset = find_dataset(d);
      const PaperCell* one_step = row != "bc" ? paper_cell(dataset->paper_table2, row) : nullptr;
      return one_step != nullptr ? one_step : paper_cell(dataset->paper_table3, row);
    };
    bool any = false;
    for (const std::string& d : names) any = any || paper(d) != nullptr;
    if (!any) continue;
    out += "| " + label(row) + ", paper |";
    for (const std::string& d : names) {
      const PaperCell* p = paper(d);
      out += p != nullptr ? " " + fixed(p->time_s, 3) + " | " + fixed(p->pos_km, 3) + " |" : " | |";
    }
    out += "\n";
  }
  return out;
}

std::string sparsity_markdown(const json& sparsity) {
  const std::vector<std::string> names = datasets_in_order(sparsity);
  std::string out = header_for(names, {"time (s)", "pos (km)"}, "sampling rate (%)");
  for (const std::string& row : rows_in_plan_order(sparsity)) {
    out += "| " + row + " |";
    for (const std::string& d : names) {
      out += " " + cell(sparsity, d, row, "rmse_time_s") + " | " + cell(sparsity, d, row, "rmse_pos_km") + " |";
    }
    out += "\n";
  }
  return out;
}

std::string timing_markdown(const json& table2, const json& table3, const json& sparsity, const json& record) {
  std::string out =
      "| table | dataset | row | runs | wall s (train + eval, summed) | s per run |\n"
      "|---|---|---|---:|---:|---:|\n";
  double total = 0.0;
  for (const auto& [name, table] :
       {std::pair<const char*, const json*>{"Table 2", &table2}, {"Table 3", &table3}, {"sparsity", &sparsity}}) {
    for (const std::string& d : datasets_in_order(*table)) {
      for (const std::string& row : rows_in_plan_order(*table)) {
        if (!(*table)[d].contains(row)) continue;
        const json& cells = (*table)[d][row];
        const double wall = cells["wall_seconds"].get<double>();
        const std::size_t runs = cells["runs"].get<std::size_t>();
        total += wall;
        out += std::string("| ") + name + " | " + dataset_label(d) + " | " + label(row) + " | " + std::to_string(runs) +
               " | " + fixed(wall, 1) + " | " + fixed(wall / static_cast<double>(runs), 1) + " |\n";
      }
    }
  }
  out += "| all | | | | " + fixed(total, 1) + " | |\n";
  if (record.is_object() && record.contains("invocations") && record["invocations"].is_array()) {
    out += "\nWall time of each invocation of `imin experiment` on this folder (experiment.json):\n\n";
    for (const json& i : record["invocations"]) {
      out += "- " + fixed(i.value("wall_seconds", 0.0), 0) + " s (" + fixed(i.value("wall_seconds", 0.0) / 60.0, 1) +
             " min): " + std::to_string(i.value("runs_made", 0)) + " runs made, " + std::to_string(i.value("jobs", 0)) +
             " at a time, protocol " + i.value("protocol", std::string("strict")) + "\n";
    }
  }
  return out;
}

std::string table_csv(const json& table) {
  std::string out = "dataset,row,metric,mean,std,n,seeds\n";
  char number[64];
  for (const std::string& d : datasets_in_order(table)) {
    for (const std::string& row : rows_in_plan_order(table)) {
      if (!table[d].contains(row)) continue;
      for (const char* metric : kMetrics) {
        const json& s = table[d][row][metric];
        std::string seeds;
        for (const json& v : s["seeds"]) {
          std::snprintf(number, sizeof number, "%.17g", v.get<double>());
          seeds += (seeds.empty() ? "" : ";") + std::string(number);
        }
        std::snprintf(number, sizeof number, "%.17g,%.17g", s["mean"].get<double>(), s["std"].get<double>());
        out +=
            d + "," + row + "," + metric + "," + number + "," + std::to_string(s["seeds"].size()) + "," + seeds + "\n";
      }
    }
  }
  return out;
}

}  // namespace imin_app::experiment

namespace imin_app::experiment {
namespace {

std::string ratio_text(double a, double b) { return b > 0.0 ? fixed(a / b, 2) : "–"; }

}  // namespace

std::string paper_protocol_markdown(const json& paper, const json& table2) {
  const std::vector<std::string> names = datasets_in_order(paper);
  std::string out = rows_beside_paper(paper, "method (paper's protocol)");
  out +=
      "\nThe released metrics beside them: RMSE_time per vehicle on the released sparse rows (s); RMSE_pos with the "
      "road lengths in metres, as LA's roadnet_len.json has them; RMSE_pos and RMSE_time (per vehicle and lane) over "
      "the expert's own span (the ring's 300 s):\n\n" +
      header_for(names, {"sparse time (s)", "pos, roads in m", "span pos (km)", "span time (s)"}, "method");
  for (const std::string& row : rows_in_plan_order(paper)) {
    out += "| " + label(row) + " |";
    for (const std::string& d : names) {
      for (const char* metric : {"rmse_time_sparse_s", "rmse_pos_roads_in_m", "span_rmse_pos_km", "span_rmse_time_s"})
        out += " " + cell(paper, d, row, metric) + " |";
    }
    out += "\n";
  }
  std::string selected;
  for (const std::string& d : names) {
    for (const std::string& row : rows_in_plan_order(paper)) {
      if (!paper[d][row].contains("selected_rmse_pos_km")) continue;
      selected += "| " + dataset_label(d) + " | " + label(row) + " | " + cell(paper, d, row, "rmse_pos_km") + " | " +
                  cell(paper, d, row, "selected_rmse_pos_km") + " | " + cell(paper, d, row, "selected_iteration") +
                  " |\n";
    }
  }
  if (!selected.empty()) {
    out +=
        "\n**Selected on the test expert** (the released practice: every checkpoint tested against the test "
        "expert, the best kept; flagged, never a result): RMSE_pos (km) of the last iterate and of the best "
        "checkpoint, and its iteration:\n\n| dataset | method | last iterate | best checkpoint (test-selected) | "
        "iteration |\n|---|---|---:|---:|---:|\n" +
        selected;
  }
  out += "\nThe same capped runs under DESIGN.md's metrics (strict RMSE_pos, km; RMSE_time of whole trips, s):\n\n" +
         header_for(names, {"time (s)", "pos (km)"}, "method");
  for (const std::string& row : rows_in_plan_order(paper)) {
    out += "| " + label(row) + " |";
    for (const std::string& d : names) {
      out += " " + cell(paper, d, row, "strict_rmse_time_s") + " | " + cell(paper, d, row, "strict_rmse_pos_km") + " |";
    }
    out += "\n";
  }
  out +=
      "\nRMSE_pos (km) cell by cell: the paper's Table 2, ours under its protocol, ours under the strict one "
      "(Table 2), and their ratios:\n\n| dataset | method | paper | ours, paper's protocol | ours, strict | paper / "
      "ours-paper | strict / ours-paper |\n|---|---|---:|---:|---:|---:|---:|\n";
  for (const std::string& d : names) {
    for (const std::string& row : rows_in_plan_order(paper)) {
      const PaperCell* p = paper_cell(find_dataset(d)->paper_table2, row);
      const double ours = paper[d][row]["rmse_pos_km"]["mean"].get<double>();
      const bool strict = table2.contains(d) && table2[d].contains(row);
      const double s = strict ? table2[d][row]["rmse_pos_km"]["mean"].get<double>() : 0.0;
      out += "| " + dataset_label(d) + " | " + label(row) + " | " + (p != nullptr ? fixed(p->pos_km, 3) : "") + " | " +
             fixed(ours, 3) + " | " + (strict ? fixed(s, 3) : "") + " | " +
             (p != nullptr ? ratio_text(p->pos_km, ours) : "") + " | " + (strict ? ratio_text(s, ours) : "") + " |\n";
    }
  }
  return out;
}

}  // namespace imin_app::experiment
