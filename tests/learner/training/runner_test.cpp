// The training runner, with a method that exists only in the tests (a method is one file plus one row): it trains,
// checkpoints and logs every iteration; a rerun of the same training continues from the checkpoint and ends where an
// uninterrupted run ends; another training starts over; a checkpoint of another method or seed is refused by name;
// a stop request stops between iterations with everything written; a diverged policy stops the run before its
// checkpoint is overwritten; train.log holds one record per iteration and the resume.
#include "learner/training/runner.hpp"

#include <gtest/gtest.h>

#include "hal/file.hpp"
#include "learner/methods/test_only_method.hpp"
#include "learner/ring_expert.hpp"
#include "support/test_files.hpp"

namespace {

const learner::MethodTable& table() {
  static const learner::MethodTable t = imin_test::table_with_steepest_bc();
  return t;
}

const learner::MethodKind& kind() { return *learner::find_method("steepest-bc", table()); }

std::unique_ptr<learner::Method> make(std::uint64_t seed, int iterations) {
  static const imin_test::RingExpert expert = imin_test::simulate_ring_expert(20);
  learner::MethodSetup setup;
  setup.expert = expert.sparse;
  setup.seed = seed;
  setup.iterations = iterations;
  setup.settings = learner::settings_for(kind(), {});
  return kind().make(setup).value();
}

learner::TrainLog header(const std::string& run) {
  learner::TrainLog log;
  log.identity = {{"method", "steepest-bc"}, {"run", run}};
  log.iterations = 3;
  return log;
}

struct Notes {
  std::vector<std::string> notes;
  int shown = 0;
  learner::RunnerHooks hooks() {
    learner::RunnerHooks h;
    h.note = [this](const std::string& n) { notes.push_back(n); };
    h.show = [this](const std::string&, bool) { ++shown; };
    return h;
  }
};

TEST(Runner, ARerunOfTheSameTrainingContinuesAndEndsWhereAnUninterruptedRunEnds) {
  const imin_test::ScratchFolder folder("runner_rerun");
  const std::string ckpt = folder.file("m.ckpt"), log = folder.file("m.train.log");
  const std::unique_ptr<learner::Method> whole = make(1, 5);
  Notes quiet;
  ASSERT_TRUE(learner::run_training(*whole, kind(), 1, header("a"), folder.file("w.ckpt"), folder.file("w.log"),
                                    learner::Resume::automatic, quiet.hooks())
                  .ok());
  EXPECT_EQ(quiet.shown, 5);
  const std::unique_ptr<learner::Method> first = make(1, 3);
  ASSERT_TRUE(
      learner::run_training(*first, kind(), 1, header("a"), ckpt, log, learner::Resume::automatic, quiet.hooks()).ok());
  Notes rerun;
  const std::unique_ptr<learner::Method> second = make(1, 5);
  const kernel::Expected<learner::TrainingOutcome> done =
      learner::run_training(*second, kind(), 1, header("a"), ckpt, log, learner::Resume::automatic, rerun.hooks());
  ASSERT_TRUE(done.ok()) << done.error().message;
  EXPECT_TRUE(done.value().resumed);
  EXPECT_EQ(done.value().done, 5u);
  EXPECT_EQ(rerun.shown, 2);
  ASSERT_EQ(rerun.notes.size(), 1u);
  EXPECT_EQ(rerun.notes[0], "imin train: continuing from " + ckpt + ", left by the same command (--fresh starts over)");
  EXPECT_EQ(second->weight_hash(), whole->weight_hash());
  // train.log: five records in order, the resume after the third.
  std::string text(8192, '\0');
  std::size_t size = 0;
  ASSERT_TRUE(hal::file_size(log.c_str(), &size).ok);
  text.resize(size);
  ASSERT_TRUE(hal::read_file(log.c_str(), text.data(), size).ok);
  const learner::TrainLog parsed = learner::parse_train_log(text, log).value();
  ASSERT_EQ(parsed.records.size(), 5u);
  EXPECT_EQ(parsed.records[4].iteration, 5u);
  EXPECT_EQ(parsed.resumed_after, std::vector<std::uint64_t>{3});
  EXPECT_EQ(parsed.records[0].figures[0].first, "loss");
  // Another training in the same place starts over, and says so.
  Notes other;
  const std::unique_ptr<learner::Method> fresh = make(1, 2);
  const kernel::Expected<learner::TrainingOutcome> over =
      learner::run_training(*fresh, kind(), 1, header("b"), ckpt, log, learner::Resume::automatic, other.hooks());
  ASSERT_TRUE(over.ok());
  EXPECT_FALSE(over.value().resumed);
  ASSERT_EQ(other.notes.size(), 1u);
  EXPECT_EQ(other.notes[0],
            "imin train: " + ckpt + " was left by a different command (see " + log + "); starting over");
}

TEST(Runner, ACheckpointOfAnotherMethodOrSeedIsRefusedByName) {
  const imin_test::ScratchFolder folder("runner_refusals");
  const std::string ckpt = folder.file("m.ckpt"), log = folder.file("m.train.log");
  Notes quiet;
  const std::unique_ptr<learner::Method> first = make(1, 2);
  ASSERT_TRUE(
      learner::run_training(*first, kind(), 1, header("a"), ckpt, log, learner::Resume::never, quiet.hooks()).ok());
  const std::unique_ptr<learner::Method> seed_two = make(2, 3);
  EXPECT_EQ(learner::run_training(*seed_two, kind(), 2, header("a"), ckpt, log, learner::Resume::always, quiet.hooks())
                .error()
                .message,
            ckpt + ": the checkpoint was made with seed 1; expected 2");
  const std::unique_ptr<learner::Method> bc = make(1, 3);
  EXPECT_EQ(learner::run_training(*bc, *learner::find_method("bc"), 1, header("a"), ckpt, log, learner::Resume::always,
                                  quiet.hooks())
                .error()
                .message,
            ckpt + ": the checkpoint is from steepest-bc training, not bc");
  EXPECT_EQ(learner::run_training(*bc, kind(), 1, header("a"), folder.file("none.ckpt"), log, learner::Resume::always,
                                  quiet.hooks())
                .error()
                .message.rfind(folder.file("none.ckpt") + ": ", 0),
            0u);
}

TEST(Runner, AStopRequestStopsBetweenIterationsWithTheCheckpointWritten) {
  const imin_test::ScratchFolder folder("runner_stop");
  const std::string ckpt = folder.file("m.ckpt"), log = folder.file("m.train.log");
  Notes quiet;
  learner::RunnerHooks hooks = quiet.hooks();
  int asked = 0;
  hooks.stop_requested = [&asked] { return ++asked > 2; };  // stop after the second iteration
  const std::unique_ptr<learner::Method> method = make(1, 5);
  const learner::TrainingOutcome outcome =
      learner::run_training(*method, kind(), 1, header("a"), ckpt, log, learner::Resume::never, hooks).value();
  EXPECT_TRUE(outcome.stopped);
  EXPECT_EQ(outcome.done, 2u);
  EXPECT_EQ(learner::load_checkpoint(ckpt).value().iteration, 2u);
}

TEST(Runner, ADivergedPolicyStopsTheRunBeforeItsCheckpointIsOverwritten) {
  const imin_test::ScratchFolder folder("runner_diverged");
  const std::string ckpt = folder.file("m.ckpt"), log = folder.file("m.train.log");
  Notes quiet;
  const std::unique_ptr<learner::Method> method = make(1, 2);
  ASSERT_TRUE(
      learner::run_training(*method, kind(), 1, header("a"), ckpt, log, learner::Resume::never, quiet.hooks()).ok());
  const std::unique_ptr<learner::Method> more = make(1, 4);
  learner::RunnerHooks hooks = quiet.hooks();
  hooks.show = [&more](const std::string&, bool) { static_cast<imin_test::SteepestBc&>(*more).poison(); };
  const kernel::Expected<learner::TrainingOutcome> run =
      learner::run_training(*more, kind(), 1, header("a"), ckpt, log, learner::Resume::automatic, hooks);
  ASSERT_FALSE(run.ok());
  EXPECT_EQ(run.error().message, "training diverged at iteration 4: the policy's weights are no longer finite; " +
                                     ckpt + " keeps iteration 3");
  EXPECT_EQ(learner::load_checkpoint(ckpt).value().iteration, 3u);
}

}  // namespace
