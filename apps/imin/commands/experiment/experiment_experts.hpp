// The expert folders of `imin experiment` (dense.csv, sparse.csv, expert.json), made once and kept:
// - ring, intersection: the kernel's own run of the dataset's expert driver;
// - la_1x4: the paper's dense.csv as it is (evaluated against), and the paper's sparse points (trained on) with the
//   features our simulator computes at them, taken from our `--cityflow-version 2019` run, which reproduces every
//   one of the paper's points (its CSV's features follow the paper's environment, which differs: data/README.md);
// - hangzhou_4x4: our 2019 run over 500 s as the dense expert (the paper's was never published) and its points at
//   the paper's sparse sightings;
// - a sampled expert (the sparsity study): the same dense points, each kept with the rate's probability.
#pragma once

#include <cstddef>
#include <string>

#include "commands/experiment/experiment_plan.hpp"

namespace imin_app::experiment {

// What expert.json records about one expert folder, for Table 1.
struct ExpertStats {
  std::size_t vehicles = 0;  // distinct vehicles in dense.csv
  std::size_t dense_points = 0;
  std::size_t sparse_points = 0;
  std::size_t sparse_vehicles = 0;
  std::size_t collision_interventions = 0;  // of the simulated run
  std::string dense_from;                   // where dense.csv came from
  std::string sparse_from;                  // where sparse.csv came from
};

// Makes the expert folder of `spec` under `root` unless its expert.json is already there, running `program` (this
// binary) for the simulation; the error (std::runtime_error) names the file and what is wrong.
ExpertStats prepare_expert(const ExpertSpec& spec, const std::string& root, const std::string& program);

}  // namespace imin_app::experiment
