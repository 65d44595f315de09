// The rules in which the two CityFlows differ — the public CityFlow (commit 81ee0f4) and the pre-release build of
// 2019 that made the paper's LA 1x4 and Hangzhou data (reference/paper-cityflow-notes.md, rules by number) — named
// once, by the stage that follows them. A Model carries its rules, filled from --cityflow-version when it is built;
// each stage reads its own part, and no code outside this header and the builder branches on the version.
#pragma once

#include "kernel/driver_kind.hpp"

namespace kernel {

struct CityflowRules {
  // Build phase: the lane paths of the routes.
  struct Paths {
    // The next lane of a route: the link whose end lane sits at the same relative place across the road
    // (rule 4), instead of the one whose end lane index is closest to the current one.
    bool proportional_next_lane = false;
  } paths;
  // Build phase and step stage 1: the spawn schedule and the entry of new vehicles.
  struct Spawns {
    // Each new vehicle draws its priority and a shuffle of its first road's lanes whose first lane leading on is
    // its own, then the thread pick (rules 2 and 3), instead of a priority and a thread pick per vehicle of a
    // step and then a lane draw per vehicle grouped by first road.
    bool shuffled_first_lane = false;
    // A waiting vehicle enters when the lane's last vehicle has moved its own length plus the newcomer's length,
    // instead of plus the newcomer's minimum gap.
    bool room_of_own_length = false;
  } spawns;
  // Step stage 2: sensing.
  struct Sense {
    // Leaders as the paper's environment chose them: a new vehicle keeps the lane's last vehicle at its creation
    // as its first leader, vehicles are found by spawn ordinal (docs/LA_FLOOR.md); the collision guard (stage 5)
    // still keeps to the vehicle really ahead.
    bool paper_leaders = false;
    // Vehicles on lanes decide with the conflict-point notices of the step before (the environment read CityFlow's
    // next speed between two steps); vehicles on lane links and new ones with the current ones.
    bool previous_step_notices = false;
  } sense;
  // Step stage 3: the cityflow driver's decision.
  struct Decide {
    // The no-collision speed gives up as soon as c > 0 and has no second bound (rule 6), the headway term assumes
    // the leader slows by half the speed difference, and a running vehicle on a lane never brakes below 0 inside
    // the interval (rule 9).
    bool build_2019_formulas = false;
  } decide;
};

// The rules of `version`.
constexpr CityflowRules cityflow_rules(CityflowVersion version) {
  const bool b = version == CityflowVersion::v2019;
  CityflowRules r;
  r.paths.proportional_next_lane = b;
  r.spawns.shuffled_first_lane = b;
  r.spawns.room_of_own_length = b;
  r.sense.paper_leaders = b;
  r.sense.previous_step_notices = b;
  r.decide.build_2019_formulas = b;
  return r;
}

}  // namespace kernel
