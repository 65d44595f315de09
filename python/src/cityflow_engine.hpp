// The engine behind imin.cityflow.Engine: a CityFlow config run by the kernel's `cityflow` driver, answering
// CityFlow's Python API (cityflow-project/CityFlow src/cityflow.cpp) in its own terms: vehicle ids `flow_<f>_<k>`,
// lane ids `<road>_<lane>`, distances on the current drivable, times in seconds.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "kernel/model.hpp"
#include "kernel/simulator.hpp"
#include "kernel/state.hpp"

namespace imin_python {

class CityflowEngine {
 public:
  // Loads the config at `config_file` under the rules `cityflow_version` ("current" or "2019"); a bad file or field
  // throws std::runtime_error with the kernel's one-line message.
  CityflowEngine(const std::string& config_file, int thread_num, const std::string& cityflow_version);

  // One step of the config's interval.
  void next_step();
  // Simulated time after the steps taken, seconds.
  double get_current_time() const;
  // Vehicles running on the network.
  std::size_t get_vehicle_count() const;
  // Ids of the running vehicles (and, with include_waiting, of those waiting to enter), in entry order.
  std::vector<std::string> get_vehicles(bool include_waiting) const;
  // Per lane id: running vehicles on it (CityFlow counts lanes only, not lane links).
  std::map<std::string, int> get_lane_vehicle_count() const;
  // Per lane id: running vehicles on it slower than 0.1 m/s.
  std::map<std::string, int> get_lane_waiting_vehicle_count() const;
  // Per lane id: the ids of the running vehicles on it, front first.
  std::map<std::string, std::vector<std::string>> get_lane_vehicles() const;
  // Per running vehicle id: speed, m/s.
  std::map<std::string, double> get_vehicle_speed() const;
  // Per running vehicle id: distance from the start of its current drivable, metres.
  std::map<std::string, double> get_vehicle_distance() const;
  // One vehicle's fields as CityFlow's strings (running, speed, distance, drivable, road, intersection, route).
  std::map<std::string, std::string> get_vehicle_info(const std::string& vehicle_id) const;
  // Id of the vehicle ahead on the same drivable, "" for none.
  std::string get_leader(const std::string& vehicle_id) const;

  // A snapshot of the whole run at this step, to load back into this engine.
  struct Archive {
    const CityflowEngine* engine;  // the engine it was taken from
    kernel::State state;
  };
  // The run's state now (CityFlow's snapshot(); kept in memory).
  Archive snapshot() const;
  // Goes back to `archive`'s step; an archive of another engine is refused (std::invalid_argument).
  void load(const Archive& archive);
  // Back to time 0, as the engine was built. `seed` is CityFlow's flag to reset its random generator: imin's
  // cityflow driver draws nothing while running (its priorities are part of the schedule), so it changes nothing.
  void reset(bool seed);

 private:
  std::string id_of(std::uint32_t ordinal) const;
  // Per lane id: the running vehicles on it slower than `slower_than_mps`.
  std::map<std::string, int> lane_counts(double slower_than_mps) const;
  std::uint32_t dense_index_of(const std::string& vehicle_id) const;  // throws for an id not running
  kernel::Model model_;
  kernel::Simulator simulator_;
  kernel::State state_;
};

}  // namespace imin_python
