// Small helpers of the step stages: walking a vehicle's planned path (the drivable k places after its current one;
// a looping path wraps around), a vehicle's length, whether a lane link is green.
#pragma once

#include <cstdint>

#include "kernel/model.hpp"
#include "kernel/state.hpp"

namespace kernel {

// The drivable `ahead` places after position `cursor` of path `path`, kNone past the end of a non-looping path.
inline std::uint32_t drivable_after(const Model& model, std::uint32_t path, std::uint32_t cursor,
                                    std::uint32_t ahead) {
  const Path& p = model.paths[path];
  std::uint32_t index = cursor + ahead;
  if (index >= p.count) {
    if (!p.loops) return kNone;
    index %= p.count;
  }
  return model.path_drivables[p.first + index];
}

// Length of running vehicle i, metres.
inline double vehicle_length_m(const Model& model, const State& state, std::uint32_t i) {
  return model.type_of(state.ordinal()[i]).length_m;
}

// Whether a signal lets lane link `link` go now (links of intersections without a light always may).
inline bool link_is_green(const Model& model, const std::uint32_t* phase, std::uint32_t link) {
  const Drivable& d = model.drivables[link];
  if (d.signal == kNone) return true;
  const Signal& signal = model.signals[d.signal];
  return model.phase_green[signal.first_green + phase[d.signal] * signal.road_link_count + d.road_link] != 0;
}

}  // namespace kernel
