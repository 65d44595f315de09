// CityFlow's conflict-point rules (roadnet.cpp Cross::canPass, vehicle.cpp getIntersectionRelatedSpeed): which
// vehicle goes first where two lane links cross or merge. Part of sensing, so that every driver model yields the
// same way and merging vehicles never meet.
#pragma once

#include <cstdint>
#include <span>

#include "kernel/model.hpp"
#include "kernel/state.hpp"

namespace kernel {

// The nearest vehicle to each side of each cross (index 2 * cross + side) and its signed distance to it.
struct CrossNotices {
  std::span<const std::uint32_t> vehicle;
  std::span<const double> distance_m;
};

// Braking distance of a vehicle of `type` at `speed` under its maximum deceleration, metres.
double min_brake_distance_m(const VehicleType& type, double speed_mps);

// For running vehicle i heading through (or on) lane link `link`, `to_link_start_m` from its start (negative
// before it): the distance to the first cross it must yield at minus its yield distance, and the foe it yields
// to. Returns false when it may pass every cross ahead.
bool find_yield_point(const Model& model, const State& state, const CrossNotices& notices, std::uint32_t i,
                      std::uint32_t link, double to_link_start_m, double interval_s, double* distance_m,
                      std::uint32_t* foe);

}  // namespace kernel
