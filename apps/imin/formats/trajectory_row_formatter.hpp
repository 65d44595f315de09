// TrajectoryRowFormatter: writes trajectory CSV rows (trajectory_csv.hpp's schema) into a caller's buffer, byte
// for byte what append_trajectory_row writes, but fast enough to keep up with the kernel. Most numbers of a row
// repeat the vehicle's previous row (a queued vehicle keeps its position, a cruising one its speed, and a row's
// speed is the previous row's action), so each vehicle keeps the text of its last numbers and a number's shortest
// exact decimal (std::to_chars's text, by write_shortest_decimal) is computed only when its bits change. The caches
// have a fixed size: memory does not grow with the run.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "kernel/model.hpp"
#include "kernel/observation.hpp"

namespace imin_app {

// A double and the text std::to_chars gives it (shortest round-trip form, at most 24 characters).
struct CachedNumber {
  std::uint64_t bits = 0;
  char text[24] = {};
  std::uint8_t length = 0;  // 0: empty
};

class TrajectoryRowFormatter {
 public:
  // Prepares the caches for `model`'s drivables and for its vehicles, at most `vehicle_entries` of them (rounded
  // down to a power of two; vehicles beyond share entries); `model` must outlive the formatter.
  explicit TrajectoryRowFormatter(const kernel::Model& model, std::size_t vehicle_entries = 8192);

  // The most bytes one row of this model can take, newline included (the caller's buffer needs this much room).
  std::size_t max_row_bytes() const { return max_row_bytes_; }

  // Writes the row of `point` at `out` (at least max_row_bytes() of room) and returns the end of what it wrote.
  char* format(const kernel::DensePoint& point, char* out);

 private:
  // What a vehicle's previous row wrote: its id and its varying numbers.
  struct VehicleRow {
    std::uint32_t ordinal = 0xFFFFFFFFu;  // whose row this is (entries are shared by ordinal modulo the size)
    std::uint8_t id_length = 0;
    char id[32] = {};
    CachedNumber speed, position, to_signal, leader_speed, gap, next_speed;
  };

  VehicleRow& row_of(std::uint32_t ordinal);

  const kernel::Model& model_;
  std::size_t max_row_bytes_ = 0;
  CachedNumber interval_;
  CachedNumber time_;
  std::vector<CachedNumber> lane_max_speed_;  // per drivable
  std::vector<VehicleRow> vehicles_;          // a power of two of entries, indexed by ordinal
};

// Writes `value`'s text at `out` from `cache` when its bits are the cached ones, else computes and caches it;
// returns the end of the text. `out` needs 24 bytes of room (the whole text buffer is copied).
char* write_cached_number(double value, CachedNumber& cache, char* out);

}  // namespace imin_app
