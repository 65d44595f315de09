#include "commands/experiment/experiment_plots.hpp"

#include "commands/experiment/experiment_plan.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "hal/file.hpp"
#include "io/atomic_file.hpp"
#include "io/child_process.hpp"
#include "io/value_or_throw.hpp"
#include "kernel/spec/cityflow_scenario.hpp"

namespace imin_app::experiment {
namespace {

namespace fs = std::filesystem;

// Runs gnuplot on `script` (written to <stem>.gp) for the PNG and then the SVG terminal.
void draw(const std::string& out, const std::string& stem, const std::string& script) {
  for (const auto& [extension, terminal] :
       {std::pair<const char*, const char*>{"png", "pngcairo size 1000,600 font 'sans,11'"},
        {"svg", "svg size 1000,600 dynamic font 'sans,11'"}}) {
    // gnuplot runs in `out`, so the scripts name their data files without a folder and can be rerun there.
    const std::string gp = stem + "." + extension + ".gp";
    const std::string image = stem + "." + extension;
    const std::string temporary = image + ".tmp";
    write_file_or_throw((fs::path(out) / gp).string(), std::string("set terminal ") + terminal +
                                                           " noenhanced\nset output '" + temporary + "'\n" + script +
                                                           "unset output\n");
    const std::string log = (fs::path(out) / (stem + ".gnuplot.log")).string();
    const ChildOutcome drawn = run_child("gnuplot", {gp}, log, log, out);
    if (!drawn.ok) {
      throw std::runtime_error("gnuplot " + gp + ": " + drawn.how + " (see " + log +
                               "; Debian's gnuplot-nox draws the figures: tools/install-deps installs it)");
    }
    fs::rename(fs::path(out) / temporary, fs::path(out) / image);
  }
}

std::string quoted(const std::string& path) { return "'" + path + "'"; }

}  // namespace

std::string plot_case_study(const std::string& out, const std::map<std::string, std::string>& tracks_by_method) {
  std::string vehicle;
  std::map<std::string, std::string> series;  // name -> "t route" lines
  for (const auto& [method, path] : tracks_by_method) {
    const std::string text = value_or_throw(kernel::spec::read_text_file(path));
    std::size_t start = text.find('\n') + 1;
    std::size_t row = 1;
    while (start < text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string::npos) end = text.size();
      const std::string line = text.substr(start, end - start);
      start = end + 1;
      ++row;
      char source[16] = {}, id[128] = {};
      double t = 0.0, route = 0.0, speed = 0.0;
      if (std::sscanf(line.c_str(), "%15[^,],%127[^,],%lf,%lf,%lf", source, id, &t, &route, &speed) != 5) {
        throw std::runtime_error(path + ": row " + std::to_string(row) +
                                 ": expected source,vehicle_id,t_s,route_m,speed_mps");
      }
      if (vehicle.empty()) vehicle = id;
      if (id != vehicle) continue;
      char point[64];
      std::snprintf(point, sizeof point, "%.3f %.3f\n", t, route);
      if (std::string(source) == "generated") {
        series[method] += point;
      } else if (method == tracks_by_method.begin()->first) {  // the expert's and its sightings, from one file
        series[source] += point;
      }
    }
  }
  if (vehicle.empty()) throw std::runtime_error("case study: the tracks files have no points");
  std::string plot = "plot ";
  const auto add = [&](const std::string& name, const std::string& style, const std::string& title) {
    const std::string data = "case_study_" + name + ".dat";
    write_file_or_throw((fs::path(out) / data).string(), series[name]);
    plot += std::string(plot.size() > 5 ? ", \\\n     " : "") + quoted(data) + " using 1:2 " + style + " title '" +
            title + "'";
  };
  add("expert", "with points pt 7 ps 0.5 lc rgb '#999999'", "expert (dense, unobserved)");
  for (const learner::MethodKind& kind : learner::builtin_methods()) {
    if (series.count(kind.name)) add(kind.name, "with lines lw 2", kind.title);
  }
  add("observed", "with points pt 9 ps 2.2 lc rgb '#d62728'", "observed by a camera");
  draw(out, "case_study",
       "set title 'Case study: vehicle " + vehicle +
           " on the ring, each method driving every vehicle (seed 1)'\n"
           "set xlabel 'time (s)'\nset ylabel 'distance travelled along the route (m)'\nset key top left box opaque\n"
           "set grid\n" +
           plot + "\n");
  return vehicle;
}

void plot_sparsity(const std::string& out, const nlohmann::json& sparsity) {
  std::string time_plot = "plot ", pos_plot = "plot ";
  int index = 0;
  for (const auto& [dataset, rows] : sparsity.items()) {
    std::vector<std::pair<int, std::string>> lines;
    for (const auto& [rate, cells] : rows.items()) {
      char line[160];
      std::snprintf(line, sizeof line, "%d %.6g %.6g %.6g %.6g\n", std::stoi(rate),
                    cells["rmse_time_s"]["mean"].get<double>(), cells["rmse_time_s"]["std"].get<double>(),
                    cells["rmse_pos_km"]["mean"].get<double>(), cells["rmse_pos_km"]["std"].get<double>());
      lines.emplace_back(std::stoi(rate), line);
    }
    std::sort(lines.begin(), lines.end());
    std::string text;
    for (const auto& l : lines) text += l.second;
    const std::string data = "sparsity_" + dataset + ".dat";
    write_file_or_throw((fs::path(out) / data).string(), text);
    const std::string sep = index++ > 0 ? ", \\\n     " : "";
    const Dataset* known = find_dataset(dataset);
    const std::string title = known != nullptr ? known->title : dataset;
    time_plot += sep + quoted(data) + " using 1:2:3 with yerrorlines lw 2 title '" + title + "'";
    pos_plot += sep + quoted(data) + " using 1:4:5 with yerrorlines lw 2 title '" + title + "'";
  }
  if (index == 0) throw std::runtime_error("sparsity study: no results to plot");
  draw(
      out, "sparsity",
      "set multiplot layout 1,2 title 'ImIn-GAIL against the sampling rate of the expert (mean and std over seeds)'\n"
      "set grid\nset key top right box opaque\nset xrange [0:105]\nset xlabel 'sampling rate of the dense expert (%)'\n"
      "set ylabel 'RMSE of travel time (s)'\nset title 'travel time'\n" +
          time_plot + "\nset ylabel 'RMSE of position (km)'\nset title 'position'\n" + pos_plot +
          "\nunset multiplot\n");
}

}  // namespace imin_app::experiment
