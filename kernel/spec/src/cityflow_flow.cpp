// CityFlow flow.json -> FlowSpec list.
#include "kernel/spec/cityflow_flow.hpp"

#include <cmath>
#include <string>

#include "id_index.hpp"
#include "json_field.hpp"
#include "kernel/spec/route_planner.hpp"

namespace kernel::spec {
namespace {

constexpr std::int64_t kLatestSecond = 100'000'000;  // about three years: far beyond any scenario

VehicleTypeSpec read_vehicle(const JsonField& field) {
  VehicleTypeSpec vehicle;
  vehicle.length_m = field.member("length").non_negative_number(true);
  vehicle.width_m = field.member("width").non_negative_number(true);
  vehicle.max_accel_mps2 = field.member("maxPosAcc").non_negative_number(true);
  vehicle.max_decel_mps2 = field.member("maxNegAcc").non_negative_number(true);
  vehicle.usual_accel_mps2 = field.member("usualPosAcc").non_negative_number(true);
  vehicle.usual_decel_mps2 = field.member("usualNegAcc").non_negative_number(true);
  vehicle.min_gap_m = field.member("minGap").non_negative_number();
  vehicle.max_speed_mps = field.member("maxSpeed").non_negative_number(true);
  vehicle.headway_s = field.member("headwayTime").non_negative_number();
  return vehicle;
}

std::vector<FlowSpec> read_flows(const JsonField& root, const NetworkSpec& network) {
  const IdIndex road_index = index_road_ids(network);
  const RoutePlanner planner(network);

  std::vector<FlowSpec> flows;
  const std::size_t count = root.array_size();
  flows.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const JsonField field = root.element(i);
    FlowSpec flow;
    flow.vehicle = read_vehicle(field.member("vehicle"));
    const JsonField route = field.member("route");
    if (route.array_size() == 0) route.fail("expected at least one road");
    for (std::size_t k = 0; k < route.array_size(); ++k) {
      const JsonField road = route.element(k);
      const std::string id = road.text();
      const std::optional<std::uint32_t> found = road_index.find(id);
      if (!found) road.fail("unknown road id '" + id + "'");
      flow.route_anchors.push_back(*found);
    }
    std::size_t unreachable = 0;
    auto planned = planner.plan(flow.route_anchors, &unreachable);
    if (!planned) {
      route.element(unreachable)
          .fail("road '" + network.roads[flow.route_anchors[unreachable]].id + "' cannot be reached from road '" +
                network.roads[flow.route_anchors[unreachable - 1]].id + "' through the network's road links");
    }
    flow.route_roads = std::move(*planned);
    const JsonField interval = field.member("interval");
    const double interval_s = interval.non_negative_number(true);
    if (interval_s > static_cast<double>(kLatestSecond)) interval.fail("expected an interval of at most 1e8 s");
    flow.interval_ms = std::llround(interval_s * 1000.0);
    if (flow.interval_ms == 0) interval.fail("expected an interval of at least 1 ms");
    // startTime and endTime are optional in CityFlow (defaults 0 and -1, "forever").
    flow.start_ms = field.has("startTime") ? field.member("startTime").integer(0, kLatestSecond) * 1000 : 0;
    const std::int64_t end_s = field.has("endTime") ? field.member("endTime").integer(-1, kLatestSecond) : -1;
    flow.end_ms = end_s < 0 ? -1 : end_s * 1000;
    if (flow.end_ms >= 0 && flow.end_ms < flow.start_ms) {
      field.member("endTime").fail("expected endTime >= startTime (" + std::to_string(flow.start_ms / 1000) + ") or -1");
    }
    flows.push_back(std::move(flow));
  }
  return flows;
}

}  // namespace

Expected<std::vector<FlowSpec>> load_cityflow_flow(std::string_view text, std::string_view file,
                                                 const NetworkSpec& network) {
  try {
    const nlohmann::json document = parse_json_document(text, file);
    return read_flows(JsonField(document, file), network);
  } catch (const SpecFailure& failure) {
    return Error{failure.message};
  }
}

}  // namespace kernel::spec
