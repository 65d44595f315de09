// The per-drivable ordered lists of running vehicles (front-most at the head), linked through State::ahead and
// State::behind: append, insert in position order, unlink.
#pragma once

#include <cstdint>

#include "kernel/state.hpp"

namespace kernel {

// Appends running vehicle i at the back of drivable d's list.
inline void append_to(State& state, std::uint32_t d, std::uint32_t i) {
  const std::uint32_t last = state.tail()[d];
  state.ahead()[i] = last;
  state.behind()[i] = kNone;
  if (last == kNone) {
    state.head()[d] = i;
  } else {
    state.behind()[last] = i;
  }
  state.tail()[d] = i;
}

// Inserts running vehicle i into drivable d's list behind every vehicle at least as far along.
inline void insert_by_position(State& state, std::uint32_t d, std::uint32_t i) {
  std::uint32_t after = kNone;  // the vehicle i goes behind
  std::uint32_t at = state.head()[d];
  while (at != kNone && state.position_m(at) >= state.position_m(i)) {
    after = at;
    at = state.behind()[at];
  }
  state.ahead()[i] = after;
  state.behind()[i] = at;
  if (after == kNone) {
    state.head()[d] = i;
  } else {
    state.behind()[after] = i;
  }
  if (at == kNone) {
    state.tail()[d] = i;
  } else {
    state.ahead()[at] = i;
  }
}

// Removes running vehicle i from drivable d's list.
inline void unlink_from(State& state, std::uint32_t d, std::uint32_t i) {
  const std::uint32_t before = state.ahead()[i];
  const std::uint32_t after = state.behind()[i];
  if (before == kNone) {
    state.head()[d] = after;
  } else {
    state.behind()[before] = after;
  }
  if (after == kNone) {
    state.tail()[d] = before;
  } else {
    state.ahead()[after] = before;
  }
  state.ahead()[i] = kNone;
  state.behind()[i] = kNone;
}

}  // namespace kernel
