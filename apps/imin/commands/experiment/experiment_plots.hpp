// The figures of `imin experiment`, drawn by gnuplot (Debian's gnuplot-nox) from data files it writes beside
// them, each as PNG and SVG: the case study (one ring vehicle's route distance over time: the expert, its sightings
// and each method's policy) and the sparsity curves (ImIn-GAIL's RMSE of time and position against the sampling
// rate, mean and standard deviation over the seeds).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace imin_app::experiment {

// Draws `<out>/case_study.{png,svg}` from the tracks.csv of each method's run (method -> path); the vehicle is
// the expert's first. Returns the vehicle's id. The error names the file that is missing or malformed.
std::string plot_case_study(const std::string& out, const std::map<std::string, std::string>& tracks_by_method);

// Draws `<out>/sparsity.{png,svg}` from the sparsity study's JSON (table_json's schema, rows = rates in percent).
void plot_sparsity(const std::string& out, const nlohmann::json& sparsity);

}  // namespace imin_app::experiment
