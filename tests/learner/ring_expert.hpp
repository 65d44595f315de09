// The learner tests' expert: the ring's IDM expert (parameter spread 0.1) seen by the ring's four cameras, as
// expert data — its dense points and its sightings, each vehicle by vehicle in time order.
#pragma once

#include <algorithm>

#include "kernel/model_builder.hpp"
#include "kernel/observation_features.hpp"
#include "kernel/sim/sim_fixtures.hpp"
#include "learner/data/expert_data.hpp"

namespace imin_test {

// The ring's camera preset (points at 0, 57.5, 115 and 172.5 m).
inline kernel::ModelOptions ring_cameras() {
  kernel::ModelOptions options;
  options.cameras = kernel::parse_camera_options("points:0,57.5,115,172.5").value();
  return options;
}

// The expert's dense points and its camera sightings.
struct RingExpert {
  learner::ExpertTrajectories dense;
  learner::ExpertTrajectories sparse;
};

// The IDM expert over `seconds` of the ring.
inline RingExpert simulate_ring_expert(int seconds) {
  struct Sink final : kernel::ObservationSink {
    const kernel::Model& model;
    RingExpert* out;
    Sink(const kernel::Model& m, RingExpert* o) : model(m), out(o) {}
    void on_point(const kernel::DensePoint& p) override {
      learner::ExpertPoint e{p.ordinal,   p.time_ms,        p.drivable, p.route_m,
                             p.speed_mps, p.next_speed_mps, {},         p.position_m};
      kernel::observation_features(model, p, e.features);
      out->dense.points.push_back(e);
      if (p.sighted) out->sparse.points.push_back(e);
    }
    void on_exit(std::uint32_t, std::int64_t, std::int64_t) override {}
  };
  kernel::ModelOptions options = ring_cameras();
  options.idm_spread = 0.1;
  const kernel::Model model = model_of("ring", kernel::DriverKind::idm, seconds, options);
  kernel::Simulator simulator(model);
  kernel::State state(model);
  RingExpert expert;
  Sink sink(model, &expert);
  for (int k = 0; k < seconds; ++k) simulator.step(state, &sink);
  const auto by_vehicle = [](const learner::ExpertPoint& a, const learner::ExpertPoint& b) {
    return a.ordinal != b.ordinal ? a.ordinal < b.ordinal : a.time_ms < b.time_ms;
  };
  std::stable_sort(expert.dense.points.begin(), expert.dense.points.end(), by_vehicle);
  std::stable_sort(expert.sparse.points.begin(), expert.sparse.points.end(), by_vehicle);
  return expert;
}

}  // namespace imin_test
