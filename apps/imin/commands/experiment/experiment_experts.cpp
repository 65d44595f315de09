#include "commands/experiment/experiment_experts.hpp"

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <vector>

#include "hal/file.hpp"
#include "io/atomic_file.hpp"
#include "io/child_process.hpp"
#include "io/value_or_throw.hpp"
#include "kernel/spec/cityflow_scenario.hpp"
#include "kernel/spec/scenario_catalog.hpp"

namespace imin_app::experiment {
namespace {

namespace fs = std::filesystem;

std::string read_text(const std::string& path) { return value_or_throw(kernel::spec::read_text_file(path)); }

// A trajectory CSV's header and rows, each row split into its cells.
struct CsvTable {
  std::string header;
  std::vector<std::string> lines;  // the rows as written
  std::vector<std::vector<std::string>> cells;
};

CsvTable read_csv(const std::string& path) {
  const std::string text = read_text(path);
  CsvTable table;
  std::size_t start = 0;
  bool first = true;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    if (line.empty()) continue;
    if (first) {
      table.header = line;
      first = false;
      continue;
    }
    std::vector<std::string> cells;
    std::size_t at = 0;
    while (true) {
      const std::size_t comma = line.find(',', at);
      cells.push_back(line.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
      if (comma == std::string::npos) break;
      at = comma + 1;
    }
    if (cells.size() != 14) {
      throw std::runtime_error(path + ": row " + std::to_string(table.lines.size() + 2) +
                               ": expected 14 columns, found " + std::to_string(cells.size()));
    }
    table.lines.push_back(line);
    table.cells.push_back(std::move(cells));
  }
  return table;
}

std::size_t distinct_vehicles(const CsvTable& table) {
  std::set<std::string> ids;
  for (const auto& row : table.cells) ids.insert(row[0]);
  return ids.size();
}

double number(const std::string& text, const std::string& where) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size()) throw std::runtime_error(where + ": '" + text + "' is not a number");
  return value;
}

// The rows of `run` (our simulation) at the (vehicle, second) keys of `paper`, checked to be the same driving
// point: the same lane, position and speed within 1 cm and 1 cm/s.
std::string rows_at_keys(const CsvTable& run, const CsvTable& paper, const std::string& paper_path) {
  std::map<std::pair<std::string, long long>, std::size_t> index;
  for (std::size_t k = 0; k < run.cells.size(); ++k) {
    index[{run.cells[k][0], std::llround(number(run.cells[k][1], "simulated dense.csv"))}] = k;
  }
  std::string out = run.header + "\n";
  for (std::size_t k = 0; k < paper.cells.size(); ++k) {
    const auto& p = paper.cells[k];
    const std::string where = paper_path + ": row " + std::to_string(k + 2);
    const auto found = index.find({p[0], std::llround(number(p[1], where))});
    if (found == index.end()) {
      throw std::runtime_error(where + ": " + p[0] + " at t = " + p[1] + " s is not in our simulated run");
    }
    const auto& r = run.cells[found->second];
    if (r[2] != p[2] || std::abs(number(r[4], where) - number(p[4], where)) > 0.01 ||
        std::abs(number(r[5], where) - number(p[5], where)) > 0.01) {
      throw std::runtime_error(where + ": " + p[0] + " at t = " + p[1] + " s: our run has lane " + r[2] + ", speed " +
                               r[4] + ", position " + r[5] + "; expected the paper's " + p[2] + ", " + p[4] + ", " +
                               p[5]);
    }
    out += run.lines[found->second] + "\n";
  }
  return out;
}

std::string join(const std::vector<std::string>& args) {
  std::string out;
  for (const std::string& a : args) out += (out.empty() ? "" : " ") + a;
  return out;
}

}  // namespace

namespace {

// Makes the expert of `spec` in `folder`: simulates it (a child `imin simulate`), takes the paper's dense and sparse
// data where they exist, and writes dense.csv, sparse.csv and the record expert.json at `marker`.
void make_expert(const ExpertSpec& spec, const std::string& root, const std::string& program, const fs::path& folder,
                 const fs::path& marker) {
  const Dataset& d = *spec.dataset;
  ExpertStats stats;
  const fs::path simulated = folder / "simulated";
  fs::create_directories(simulated);
  std::vector<std::string> args = {"simulate",
                                   "--scenario",
                                   d.scenario,
                                   "--seed",
                                   std::to_string(d.scenario_seed),
                                   "--cityflow-version",
                                   d.cityflow_version,
                                   "--duration",
                                   std::to_string(static_cast<int>(d.duration_s))};
  args.insert(args.end(), d.driver_args.begin(), d.driver_args.end());
  if (!spec.cameras().empty()) args.insert(args.end(), {"--cameras", spec.cameras()});
  args.insert(args.end(), {"--out", spec.folder() + "/simulated"});
  const ChildOutcome made =
      run_child(program, args, (folder / "simulate.stdout").string(), (folder / "simulate.stderr").string(), root);
  if (!made.ok) {
    throw std::runtime_error("expert " + spec.folder() + ": imin " + join(args) + ": " + made.how + " (see " +
                             (folder / "simulate.stderr").string() + ")");
  }
  const nlohmann::json summary = nlohmann::json::parse(read_text((simulated / "summary.json").string()));
  stats.collision_interventions = summary.at("collision_interventions").get<std::size_t>();
  if (stats.collision_interventions != 0) {
    throw std::runtime_error("expert " + spec.folder() + ": the simulated run had " +
                             std::to_string(stats.collision_interventions) +
                             " collision-guard interventions; expected 0 for an expert");
  }
  const CsvTable run_dense = read_csv((simulated / "dense.csv").string());
  const std::string data = kernel::spec::data_directory() + "/";
  // dense.csv: the paper's where it exists, else our run.
  std::string dense_text;
  if (!d.paper_dense.empty()) {
    dense_text = read_text(data + d.paper_dense);
    stats.dense_from = "the paper's data/" + d.paper_dense;
  } else {
    dense_text = read_text((simulated / "dense.csv").string());
    stats.dense_from = "imin " + join(args);
  }
  // sparse.csv: the paper's sightings with our features, or our cameras.
  std::string sparse_text;
  if (!d.paper_sparse.empty() && spec.rate_percent == 0) {
    sparse_text = rows_at_keys(run_dense, read_csv(data + d.paper_sparse), "data/" + d.paper_sparse);
    stats.sparse_from = "the paper's data/" + d.paper_sparse + " (every point found in our run; its features ours)";
  } else {
    sparse_text = read_text((simulated / "sparse.csv").string());
    stats.sparse_from = spec.cameras().empty() ? "the dataset's cameras" : "--cameras " + spec.cameras();
  }
  write_file_or_throw((folder / "dense.csv").string(), dense_text);
  write_file_or_throw((folder / "sparse.csv").string(), sparse_text);
  const CsvTable dense = read_csv((folder / "dense.csv").string());
  const CsvTable sparse = read_csv((folder / "sparse.csv").string());
  const nlohmann::json record = {{"dataset", d.name},
                                 {"rate_percent", spec.rate_percent},
                                 {"vehicles", distinct_vehicles(dense)},
                                 {"dense_points", dense.lines.size()},
                                 {"sparse_points", sparse.lines.size()},
                                 {"sparse_vehicles", distinct_vehicles(sparse)},
                                 {"collision_interventions", stats.collision_interventions},
                                 {"simulated_by", "imin " + join(args)},
                                 {"dense_from", stats.dense_from},
                                 {"sparse_from", stats.sparse_from}};
  write_file_or_throw(marker.string(), record.dump(2) + "\n");
}

// The record of an expert made before, read back; refused naming it when it is not what make_expert writes.
ExpertStats read_expert_record(const fs::path& marker, const fs::path& folder) {
  ExpertStats stats;
  const nlohmann::json record = nlohmann::json::parse(read_text(marker.string()), nullptr, false);
  try {
    if (record.is_discarded()) throw std::runtime_error("not JSON");
    stats.vehicles = record.at("vehicles").get<std::size_t>();
    stats.dense_points = record.at("dense_points").get<std::size_t>();
    stats.sparse_points = record.at("sparse_points").get<std::size_t>();
    stats.sparse_vehicles = record.at("sparse_vehicles").get<std::size_t>();
    stats.collision_interventions = record.at("collision_interventions").get<std::size_t>();
    stats.dense_from = record.at("dense_from").get<std::string>();
    stats.sparse_from = record.at("sparse_from").get<std::string>();
  } catch (const std::exception& error) {
    throw std::runtime_error(marker.string() + ": " + error.what() + "; expected the record imin experiment writes " +
                             "(remove " + folder.string() + " to make the expert again)");
  }
  return stats;
}

}  // namespace

ExpertStats prepare_expert(const ExpertSpec& spec, const std::string& root, const std::string& program) {
  const fs::path folder = fs::path(root) / spec.folder();
  const fs::path marker = folder / "expert.json";
  if (!fs::exists(marker)) make_expert(spec, root, program, folder, marker);
  return read_expert_record(marker, folder);
}

}  // namespace imin_app::experiment
