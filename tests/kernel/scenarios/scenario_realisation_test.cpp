// Tuning realisations: realisation 0 is the scenario itself; on LA 1x4 (one departure per flow) realisation k is
// the departures from k x 600 s on, moved k x 600 s earlier; on the intersection (periodic flows) every flow keeps
// its route and interval and starts at a phase in [0, interval), other for another k, the same for the same k.
#include "kernel/scenarios/scenario_realisation.hpp"

#include <gtest/gtest.h>

#include "kernel/spec/scenario_catalog.hpp"

namespace {

kernel::spec::ScenarioSpec loaded(const std::string& name) {
  kernel::Expected<kernel::spec::ScenarioSpec> s = kernel::spec::load_scenario(name);
  EXPECT_TRUE(s.ok()) << s.error().message;
  return s.value();
}

TEST(ScenarioRealisation, OneDepartureFlowsAreALaterWindowOfTheSameDemand) {
  const kernel::spec::ScenarioSpec la = loaded("la_1x4");
  EXPECT_EQ(kernel::scenario_realisation(la, 0).flows.size(), la.flows.size());
  for (const std::uint32_t k : {1u, 2u}) {
    const kernel::spec::ScenarioSpec r = kernel::scenario_realisation(la, k);
    const std::int64_t shift = kernel::kRealisationShiftMs * k;
    std::size_t expected = 0;
    for (const kernel::spec::FlowSpec& f : la.flows) expected += f.start_ms >= shift ? 1 : 0;
    ASSERT_EQ(r.flows.size(), expected);
    ASSERT_GT(expected, 100u) << "LA's demand runs to 1,920 s";
    std::size_t at = 0;
    for (const kernel::spec::FlowSpec& f : la.flows) {
      if (f.start_ms < shift) continue;
      const kernel::spec::FlowSpec& g = r.flows[at++];
      EXPECT_EQ(g.start_ms, f.start_ms - shift);
      EXPECT_EQ(g.end_ms, f.end_ms - shift);
      EXPECT_EQ(g.route_roads, f.route_roads);
    }
  }
}

TEST(ScenarioRealisation, PeriodicFlowsKeepTheirRatesAtSeededPhases) {
  const kernel::spec::ScenarioSpec x = loaded("intersection");
  const kernel::spec::ScenarioSpec r1 = kernel::scenario_realisation(x, 1), again = kernel::scenario_realisation(x, 1),
                                   r2 = kernel::scenario_realisation(x, 2);
  ASSERT_EQ(r1.flows.size(), x.flows.size());
  bool moved = false, differs = false;
  for (std::size_t f = 0; f < x.flows.size(); ++f) {
    EXPECT_EQ(r1.flows[f].interval_ms, x.flows[f].interval_ms);
    EXPECT_EQ(r1.flows[f].route_roads, x.flows[f].route_roads);
    const std::int64_t phase = r1.flows[f].start_ms - x.flows[f].start_ms;
    EXPECT_GE(phase, 0);
    EXPECT_LT(phase, x.flows[f].interval_ms);
    EXPECT_EQ(again.flows[f].start_ms, r1.flows[f].start_ms);
    moved = moved || phase != 0;
    differs = differs || r2.flows[f].start_ms != r1.flows[f].start_ms;
  }
  EXPECT_TRUE(moved);
  EXPECT_TRUE(differs);
}

}  // namespace
