// Tuning realisations (issue 27): the same traffic process as a scenario, with other departures, so that settings
// can be tuned on trajectories that are not the ones evaluated on. Realisation 0 is the scenario itself. For
// k >= 1:
// - a flow of one departure (as the paper's LA and Hangzhou files list every vehicle) departs k x 600 s earlier, and
//   is dropped if that is before 0: a later window of the same recorded demand, starting from an empty network;
// - a flow of several departures keeps its interval and its span, which start later by a phase drawn uniformly in
//   [0, interval) to the millisecond, per flow, from RandomStream(k, kRealisationPhases): the same rates with other
//   departure times (the built-in intersection's flows).
// Vehicles placed on the network (the ring's) are left as they are: the ring's realisations are its seeds.
#pragma once

#include <cstdint>

#include "kernel/spec/scenario_spec.hpp"

namespace kernel {

// The shift of a one-departure flow per realisation, ms.
inline constexpr std::int64_t kRealisationShiftMs = 600'000;
// The stream of the periodic flows' phases (under the realisation number as the seed).
inline constexpr std::uint64_t kRealisationPhases = 0x7265'616c'6973'0001ull;  // "realis", 1

// Realisation `k` of `scenario` (its flows changed as above; everything else kept).
spec::ScenarioSpec scenario_realisation(spec::ScenarioSpec scenario, std::uint32_t k);

}  // namespace kernel
