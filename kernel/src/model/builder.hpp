// The model builder's working state, shared by its files, one per concept: lanes, links and their conflict
// points (lanes.cpp), signals (signals.cpp), the lane paths of routes (paths.cpp), the spawn schedule
// (spawn_schedule.cpp), cameras (cameras.cpp), capacity (capacity.cpp), and the order they run in
// (model_builder.cpp). Private to kernel/src.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "kernel/model_builder.hpp"
#include "model/geometry.hpp"

namespace kernel::model_build {

using model::Polyline;

// `value` printed for a message ("%.6g").
std::string fmt(double value);

// The roadnet's name in messages: its path, or "scenario <name>".
std::string roadnet_name(const spec::ScenarioSpec& scenario);

// Whether lane `lane` has a lane link into road `road`.
bool lane_leads_to(const Model& model, std::uint32_t lane, std::uint32_t road);

// The builder's working state: the Model under construction plus the geometry it needs only while building.
class Builder {
 public:
  Builder(const spec::ScenarioSpec& scenario, const ModelOptions& options)
      : scenario_(scenario), network_(scenario.network), options_(options) {}

  Expected<Model> build();

 private:
  std::optional<Error> build_lanes();
  void build_links();
  void build_crosses();
  std::optional<Error> build_signals();
  std::optional<Error> build_spawns();
  // The spawn schedule's parts (spawn_schedule.cpp): the flows' vehicles in time order, CityFlow's random draws
  // for them by the rules of the version, the spawns of placed and of flow vehicles, the driver parameters.
  struct Pending {
    std::int64_t time_ms;
    std::uint32_t flow;
    std::uint32_t k;
    std::int32_t priority = 0;
    std::uint32_t lane_draw = 0;   // current: the draw that picks the first lane among those that lead on
    std::uint32_t first_lane = 0;  // 2019: the first lane's index on the first road
  };
  std::optional<Error> flow_vehicles(std::vector<Pending>* pending) const;
  void draw_shuffled_first_lanes(std::vector<Pending>& pending) const;
  void draw_lanes_by_step(std::vector<Pending>& pending) const;
  std::optional<Error> add_placed_spawns();
  std::optional<Error> add_flow_spawns(const std::vector<Pending>& pending);
  void assign_driver_params();
  std::optional<Error> build_cameras();
  std::optional<Error> check_capacity();
  std::optional<std::uint32_t> plan_path(const std::vector<std::uint32_t>& roads, std::uint32_t first_lane, bool loops);
  std::uint32_t vehicle_type(const spec::VehicleTypeSpec& spec);
  DriverParams driver_params(const VehicleType& type, std::uint32_t ordinal) const;
  std::uint32_t lane_drivable(std::uint32_t road, std::uint32_t lane) const { return road_first_lane_[road] + lane; }

  const spec::ScenarioSpec& scenario_;
  const spec::NetworkSpec& network_;
  const ModelOptions& options_;
  Model model_;
  std::vector<std::uint32_t> road_first_lane_;
  std::vector<Polyline> drivable_points_;        // trimmed centre lines of lanes, then link curves
  std::vector<Polyline> untrimmed_lane_points_;  // CityFlow draws link curves from these
  std::vector<std::vector<std::uint32_t>> intersection_links_;
  std::vector<std::vector<std::uint32_t>> lane_out_links_;
  std::map<std::pair<std::vector<std::uint32_t>, std::pair<std::uint32_t, bool>>, std::uint32_t> path_cache_;
  std::string bad_link_;  // the first lane link without length, reported after build_links
};

}  // namespace kernel::model_build
