// The method-kind table: the built-in rows in the paper's order with their units, budgets and options; lookups by
// name; the settings of a row from what was given and its defaults. A method that exists only in the tests
// (test_only_method.hpp: one file plus one row) joins a table of its own and is found, named, built and trained
// through the same table as the built-in ones.
#include "learner/methods/method_kind.hpp"

#include <gtest/gtest.h>

#include "learner/methods/test_only_method.hpp"
#include "learner/ring_expert.hpp"

namespace {

TEST(MethodKind, TheBuiltInRowsAreThePapersFiveMethodsInItsOrder) {
  std::vector<std::string> names;
  for (const learner::MethodKind& kind : learner::builtin_methods()) names.push_back(kind.name);
  EXPECT_EQ(names, (std::vector<std::string>{"cfm-rs", "cfm-ts", "bc", "gail", "imin-gail"}));
  EXPECT_EQ(learner::method_names(), "cfm-rs, cfm-ts, bc, gail or imin-gail");
  EXPECT_EQ(learner::find_method("imin-gail")->title, "ImIn-GAIL");
  EXPECT_TRUE(learner::find_method("imin-gail")->needs_cameras);
  EXPECT_EQ(learner::find_method("cfm-ts")->default_iterations, 30);
  EXPECT_EQ(learner::find_method("cfm-rs")->trains, learner::Trains::krauss);
  EXPECT_EQ(learner::find_method("bc")->unit, "epoch");
  EXPECT_EQ(learner::find_method("magic"), nullptr);
  // Each option is declared once, even when two rows share it (rollouts).
  std::vector<std::string> options;
  for (const learner::MethodOption& o : learner::all_method_options()) options.push_back(o.name);
  EXPECT_EQ(std::count(options.begin(), options.end(), "rollouts"), 1);
  EXPECT_NE(std::find(options.begin(), options.end(), "indnet-lr"), options.end());
}

TEST(MethodKind, SettingsAreTheGivenValuesAndTheRowsDefaultsForTheRest) {
  const learner::MethodKind& gail = *learner::find_method("gail");
  const learner::MethodSettings s = learner::settings_for(gail, {{"discriminator-lr", 1e-4}, {"lambda", 0.9}});
  EXPECT_EQ(s.number("discriminator-lr"), 1e-4);
  EXPECT_EQ(s.integer("discriminator-epochs"), 10);
  EXPECT_EQ(s.integer("rollouts"), 1);
  EXPECT_EQ(s.values.size(), gail.options.size()) << "an option of another row (lambda) is not gail's";
  EXPECT_EQ(learner::settings_for(*learner::find_method("imin-gail"), {}).number("observed-share"), -1.0);
}

TEST(MethodKind, AMethodOfOneFileAndOneRowIsFoundBuiltAndTrainedThroughTheTable) {
  const learner::MethodTable table = imin_test::table_with_steepest_bc();
  EXPECT_EQ(learner::method_names(table), "cfm-rs, cfm-ts, bc, gail, imin-gail or steepest-bc");
  EXPECT_EQ(learner::find_method("steepest-bc"), nullptr) << "the built-in table does not know it";
  const learner::MethodKind* kind = learner::find_method("steepest-bc", table);
  ASSERT_NE(kind, nullptr);
  EXPECT_EQ(learner::all_method_options(table).back().name, "step");
  static const imin_test::RingExpert expert = imin_test::simulate_ring_expert(20);
  learner::MethodSetup setup;
  setup.expert = expert.sparse;
  setup.seed = 3;
  setup.iterations = 4;
  setup.settings = learner::settings_for(*kind, {});
  const std::unique_ptr<learner::Method> method = kind->make(setup).value();
  double first = 0.0, last = 0.0;
  while (!method->finished()) {
    const learner::IterationReport r = method->iterate();
    (r.iteration == 1 ? first : last) = r.figures[0].value;
  }
  EXPECT_EQ(method->iterations_done(), 4u);
  EXPECT_LT(last, first) << "the loss falls";
}

}  // namespace
