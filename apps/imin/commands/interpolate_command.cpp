#include "commands/interpolate_command.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "commands/run_options.hpp"
#include "formats/expert_csv.hpp"
#include "formats/model_io.hpp"
#include "formats/trajectory_csv.hpp"
#include "io/atomic_file.hpp"
#include "io/value_or_throw.hpp"
#include "learner/data/gap_filling.hpp"

namespace imin_app {
namespace {

struct InterpolateOptions {
  std::string method;
  RunSpec spec;
  std::string expert;
  std::string out;
  learner::KalmanNoise noise;
  bool json = false;
};

// Shortest round-trip text of a double.
std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

// The observed and filled points, vehicle by vehicle in time order, as `imin interpolate --out` writes them.
std::string filled_csv(const kernel::Model& model, const learner::ExpertTrajectories& sparse,
                       const learner::FilledGaps& f) {
  struct Row {
    std::uint32_t ordinal;
    std::int64_t time_ms;
    double route_m, speed_mps;
    bool observed;
  };
  std::vector<Row> rows;
  for (const learner::ExpertPoint& p : sparse.points)
    rows.push_back({p.ordinal, p.time_ms, p.route_m, p.speed_mps, true});
  for (std::size_t q = 0; q < f.gaps.queries.size(); ++q) {
    const learner::InterpolationPlace& w = f.gaps.queries.places[q];
    rows.push_back({w.ordinal, w.time_ms, f.where[q].route_m, f.where[q].speed_mps, false});
  }
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    return a.ordinal != b.ordinal ? a.ordinal < b.ordinal : a.time_ms < b.time_ms;
  });
  std::string csv = "vehicle_id,t_s,route_m,speed_mps,observed\n";
  for (const Row& r : rows) {
    csv += vehicle_id(model, r.ordinal) + "," + number(static_cast<double>(r.time_ms) / 1000.0) + "," +
           number(r.route_m) + "," + number(r.speed_mps) + (r.observed ? ",1\n" : ",0\n");
  }
  return csv;
}

}  // namespace

void add_interpolate_command(CLI::App& app) {
  auto options = std::make_shared<InterpolateOptions>();
  CLI::App* command = app.add_subcommand(
      "interpolate",
      "Fill the gaps between an expert's sightings (linear, pchip, kalman or a trained indnet interpolator)");
  command->add_option("--method", options->method, "linear, pchip, kalman or indnet")->required();
  command->add_option("--model", options->spec.model, "indnet: the trained interpolator (.imn, float32 or int16)");
  add_scenario_options(*command, options->spec, ScenarioRole::expert);
  command->add_option("--expert", options->expert, "The expert's folder: sparse.csv (and dense.csv to score against)")
      ->required();
  command->add_option("--kalman-q", options->noise.acceleration_density, "kalman: white-acceleration density, m^2/s^3")
      ->default_str("3")
      ->check(CLI::PositiveNumber);
  command
      ->add_option("--out", options->out, "The recovered trajectories: CSV vehicle_id,t_s,route_m,speed_mps,observed")
      ->required();
  command->add_flag("--json", options->json, "Print one JSON object");
  command->callback([options] {
    const InterpolateOptions& o = *options;
    const std::string sparse_path = (std::filesystem::path(o.expert) / "sparse.csv").string();
    const std::string dense_path = (std::filesystem::path(o.expert) / "dense.csv").string();
    const bool has_truth = std::filesystem::exists(dense_path);
    RunSpec spec = o.spec;
    spec.driver = "cityflow";
    spec.cameras = "none";
    spec.model.clear();
    spec.duration_s = std::max(
        1.0, std::max(expert_last_time_s(sparse_path), has_truth ? expert_last_time_s(dense_path) : 0.0) + 1.0);
    const kernel::Model model = value_or_throw(prepare_run(spec)).model;
    const learner::ExpertTrajectories sparse = value_or_throw(read_expert_csv(sparse_path, model));
    LoadedModelFile interpolator;
    if (o.method == "indnet") {
      if (o.spec.model.empty())
        throw std::runtime_error("--method indnet: expected --model with a trained interpolator (.imn)");
      interpolator = value_or_throw(load_model_file(o.spec.model));
    }
    const learner::FilledGaps f = value_or_throw(
        learner::fill_expert_gaps(o.method, sparse, model.interval_ms,
                                  o.method == "indnet" ? &interpolator.model : nullptr, o.spec.model, 20.0, o.noise));
    if (const std::string warning = learner::vehicles_without_gaps_warning(f.gaps); !warning.empty()) {
      std::fprintf(stderr, "warning: %s: %s\n", sparse_path.c_str(), warning.c_str());
    }
    write_file_or_throw(o.out, filled_csv(model, sparse, f));
    learner::RecoveryError e;
    if (has_truth) {
      e = learner::recovery_error(f.gaps, f.where, value_or_throw(read_expert_csv(dense_path, model)));
    }
    if (o.json) {
      nlohmann::json out = {{"method", o.method},
                            {"filled_points", f.gaps.queries.size()},
                            {"observed_points", sparse.points.size()},
                            {"vehicles", f.gaps.vehicles},
                            {"vehicles_without_gaps", f.gaps.vehicles_without_gaps}};
      if (has_truth) {
        out["scored_points"] = e.points;
        out["rmse_position_m"] = e.position_m;
        out["rmse_speed_mps"] = e.speed_mps;
      }
      std::printf("%s\n", out.dump().c_str());
    } else {
      std::printf("wrote %s: %zu observed and %zu filled points of %zu vehicles\n", o.out.c_str(), sparse.points.size(),
                  f.gaps.queries.size(), f.gaps.vehicles);
      if (has_truth) {
        std::printf("against %s at %zu filled points: rmse position %.4f m, speed %.4f m/s\n", dense_path.c_str(),
                    e.points, e.position_m, e.speed_mps);
      }
    }
  });
}

}  // namespace imin_app
