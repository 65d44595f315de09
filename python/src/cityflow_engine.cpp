#include "cityflow_engine.hpp"

#include <limits>
#include <stdexcept>

#include "kernel/model_builder.hpp"
#include "kernel/spec/cityflow_scenario.hpp"

namespace imin_python {
namespace {

// How long a model is built for: CityFlow runs as long as it is stepped; imin's schedule is made up front, for a
// day of simulated time.
constexpr std::int64_t kScheduleMs = 86'400'000;

// CityFlow's waiting threshold (Engine::getLaneWaitingVehicleCount): speed below 0.1 m/s.
constexpr double kWaitingSpeedMps = 0.1;

kernel::Model model_of(const std::string& config_file, int thread_num, const std::string& cityflow_version) {
  if (thread_num < 1) throw std::invalid_argument("thread_num " + std::to_string(thread_num) + ": expected 1 or more");
  kernel::ModelOptions options;
  if (cityflow_version == "current") {
    options.cityflow_version = kernel::CityflowVersion::current;
  } else if (cityflow_version == "2019") {
    options.cityflow_version = kernel::CityflowVersion::v2019;
  } else {
    throw std::invalid_argument("cityflow_version '" + cityflow_version + "': expected 'current' or '2019'");
  }
  kernel::Expected<kernel::spec::ScenarioSpec> scenario = kernel::spec::load_cityflow_scenario(config_file);
  if (!scenario.ok()) throw std::runtime_error(scenario.error().message);
  options.duration_ms = kScheduleMs;
  options.driver = kernel::DriverKind::cityflow;
  options.use_signal_plan = false;  // the roadnet's own phase times, as CityFlow runs them
  kernel::Expected<kernel::Model> model = kernel::build_model(scenario.value(), options);
  if (!model.ok()) throw std::runtime_error(model.error().message);
  return std::move(model).value();
}

}  // namespace

CityflowEngine::CityflowEngine(const std::string& config_file, int thread_num, const std::string& cityflow_version)
    : model_(model_of(config_file, thread_num, cityflow_version)), simulator_(model_), state_(model_) {}

void CityflowEngine::next_step() {
  if (state_.counters().tick * model_.interval_ms >= kScheduleMs) {
    throw std::runtime_error("next_step: imin's schedule of this config ends after a day of simulated time");
  }
  simulator_.step(state_, nullptr);
}

double CityflowEngine::get_current_time() const { return static_cast<double>(state_.time_ms(model_)) / 1000.0; }

std::size_t CityflowEngine::get_vehicle_count() const { return state_.counters().running; }

std::string CityflowEngine::id_of(std::uint32_t ordinal) const {
  const kernel::Spawn& s = model_.spawns[ordinal];
  return "flow_" + std::to_string(s.flow) + "_" + std::to_string(s.index_in_flow);
}

std::vector<std::string> CityflowEngine::get_vehicles(bool include_waiting) const {
  std::vector<std::string> ids;
  const std::uint32_t running = state_.counters().running;
  for (std::uint32_t i = 0; i < running; ++i) ids.push_back(id_of(state_.ordinal()[i]));
  if (include_waiting) {
    const auto status = state_.status();
    for (std::uint32_t o = 0; o < state_.counters().next_spawn; ++o) {
      if (status[o] == kernel::VehicleStatus::waiting) ids.push_back(id_of(o));
    }
  }
  return ids;
}

std::map<std::string, int> CityflowEngine::lane_counts(double slower_than_mps) const {
  std::map<std::string, int> counts;
  for (const kernel::Drivable& d : model_.drivables) {
    if (d.kind == kernel::DrivableKind::lane) counts[d.id] = 0;
  }
  for (std::uint32_t i = 0; i < state_.counters().running; ++i) {
    const kernel::Drivable& d = model_.drivables[state_.drivable()[i]];
    if (d.kind == kernel::DrivableKind::lane && state_.speed_mps()[i] < slower_than_mps) ++counts[d.id];
  }
  return counts;
}

std::map<std::string, int> CityflowEngine::get_lane_vehicle_count() const {
  return lane_counts(std::numeric_limits<double>::infinity());
}

std::map<std::string, int> CityflowEngine::get_lane_waiting_vehicle_count() const {
  return lane_counts(kWaitingSpeedMps);
}

std::map<std::string, std::vector<std::string>> CityflowEngine::get_lane_vehicles() const {
  std::map<std::string, std::vector<std::string>> lanes;
  for (std::uint32_t k = 0; k < model_.drivables.size(); ++k) {
    const kernel::Drivable& d = model_.drivables[k];
    if (d.kind != kernel::DrivableKind::lane) continue;
    std::vector<std::string>& ids = lanes[d.id];
    for (std::uint32_t i = state_.head()[k]; i != kernel::kNone; i = state_.behind()[i]) {
      ids.push_back(id_of(state_.ordinal()[i]));
    }
  }
  return lanes;
}

std::map<std::string, double> CityflowEngine::get_vehicle_speed() const {
  std::map<std::string, double> speeds;
  for (std::uint32_t i = 0; i < state_.counters().running; ++i)
    speeds[id_of(state_.ordinal()[i])] = state_.speed_mps()[i];
  return speeds;
}

std::map<std::string, double> CityflowEngine::get_vehicle_distance() const {
  std::map<std::string, double> distances;
  for (std::uint32_t i = 0; i < state_.counters().running; ++i)
    distances[id_of(state_.ordinal()[i])] = state_.position_m(i);
  return distances;
}

std::uint32_t CityflowEngine::dense_index_of(const std::string& vehicle_id) const {
  for (std::uint32_t i = 0; i < state_.counters().running; ++i) {
    if (id_of(state_.ordinal()[i]) == vehicle_id) return i;
  }
  throw std::out_of_range("vehicle '" + vehicle_id + "' is not running");
}

std::map<std::string, std::string> CityflowEngine::get_vehicle_info(const std::string& vehicle_id) const {
  const std::uint32_t i = dense_index_of(vehicle_id);
  const kernel::Drivable& d = model_.drivables[state_.drivable()[i]];
  std::map<std::string, std::string> info;
  info["running"] = "1";
  info["speed"] = std::to_string(state_.speed_mps()[i]);
  info["distance"] = std::to_string(state_.position_m(i));
  info["drivable"] = d.id;
  if (d.kind == kernel::DrivableKind::lane) info["road"] = model_.road_ids[d.road];
  return info;
}

std::string CityflowEngine::get_leader(const std::string& vehicle_id) const {
  const std::uint32_t ahead = state_.ahead()[dense_index_of(vehicle_id)];
  return ahead == kernel::kNone ? std::string() : id_of(state_.ordinal()[ahead]);
}

CityflowEngine::Archive CityflowEngine::snapshot() const { return Archive{this, state_}; }

void CityflowEngine::load(const Archive& archive) {
  if (archive.engine != this) throw std::invalid_argument("load: the archive is another engine's snapshot");
  state_ = archive.state;
}

void CityflowEngine::reset(bool) { state_ = kernel::State(model_); }

}  // namespace imin_python
