#include "formats/trajectory_row_formatter.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

#include "formats/shortest_decimal.hpp"
#include "formats/trajectory_csv.hpp"
#include "hal/fatal.hpp"

namespace imin_app {
namespace {

constexpr std::size_t kNumberRoom = sizeof(CachedNumber::text);  // the longest shortest double: 24 characters

// Copies a short text with a fixed-size copy (its buffer has `Room` bytes) and returns the end of its length.
template <std::size_t Room>
char* put_fixed(const char (&text)[Room], std::size_t length, char* out) {
  std::memcpy(out, text, Room);
  return out + length;
}

char* put(const char* text, std::size_t length, char* out) {
  std::memcpy(out, text, length);
  return out + length;
}

}  // namespace

char* write_cached_number(double value, CachedNumber& cache, char* out) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(value);
  if (cache.length == 0 || cache.bits != bits) {
    cache.length = static_cast<std::uint8_t>(write_shortest_decimal(value, cache.text) - cache.text);
    cache.bits = bits;
  }
  return put_fixed(cache.text, cache.length, out);
}

TrajectoryRowFormatter::TrajectoryRowFormatter(const kernel::Model& model, std::size_t vehicle_entries)
    : model_(model), lane_max_speed_(model.drivables.size()) {
  std::size_t longest_lane = 0;
  for (const kernel::Drivable& d : model.drivables) longest_lane = std::max(longest_lane, d.id.size());
  // Id, lane, eleven numbers, three flags, thirteen commas and the newline, plus the slack of a fixed-size copy.
  max_row_bytes_ = sizeof(VehicleRow::id) + longest_lane + 11 * kNumberRoom + 3 + 13 + 1 + kNumberRoom;
  std::size_t entries = 1;
  while (entries < model.spawns.size() && entries * 2 <= vehicle_entries) entries *= 2;
  vehicles_.resize(entries);
  char unused[kNumberRoom];
  write_cached_number(static_cast<double>(model.interval_ms) / 1000.0, interval_, unused);
}

TrajectoryRowFormatter::VehicleRow& TrajectoryRowFormatter::row_of(std::uint32_t ordinal) {
  VehicleRow& row = vehicles_[ordinal & (vehicles_.size() - 1)];
  if (row.ordinal == ordinal) return row;
  row = VehicleRow{};
  row.ordinal = ordinal;
  // Once per vehicle and cache entry: the id as trajectory_csv.hpp defines it.
  const std::string id = vehicle_id(model_, ordinal);
  IMIN_ASSERT(id.size() <= sizeof row.id, "a vehicle id longer than its cache entry");
  std::memcpy(row.id, id.data(), id.size());
  row.id_length = static_cast<std::uint8_t>(id.size());
  return row;
}

char* TrajectoryRowFormatter::format(const kernel::DensePoint& p, char* out) {
  VehicleRow& row = row_of(p.ordinal);
  out = put_fixed(row.id, row.id_length, out);
  *out++ = ',';
  out = write_cached_number(static_cast<double>(p.time_ms) / 1000.0, time_, out);
  *out++ = ',';
  const std::string& lane = model_.drivables[p.drivable].id;
  out = put(lane.data(), lane.size(), out);
  *out++ = ',';
  out = put_fixed(interval_.text, interval_.length, out);
  *out++ = ',';
  // A row's speed is, but for a collision guard or a policy's rounding, the action of the vehicle's previous row.
  if (row.next_speed.length != 0 && row.next_speed.bits == std::bit_cast<std::uint64_t>(p.speed_mps)) {
    out = put_fixed(row.next_speed.text, row.next_speed.length, out);
  } else {
    out = write_cached_number(p.speed_mps, row.speed, out);
  }
  *out++ = ',';
  out = write_cached_number(p.position_m, row.position, out);
  *out++ = ',';
  out = write_cached_number(p.max_speed_mps, lane_max_speed_[p.drivable], out);
  out = put(p.exit_lane ? ",1," : ",0,", 3, out);
  out = write_cached_number(p.distance_to_signal_m, row.to_signal, out);
  out = put(p.green ? ",1," : ",0,", 3, out);
  out = put(p.has_leader ? "1," : "0,", 2, out);
  out = write_cached_number(p.leader_speed_mps, row.leader_speed, out);
  *out++ = ',';
  out = write_cached_number(p.gap_m, row.gap, out);
  *out++ = ',';
  out = write_cached_number(p.next_speed_mps, row.next_speed, out);
  *out++ = '\n';
  return out;
}

}  // namespace imin_app
