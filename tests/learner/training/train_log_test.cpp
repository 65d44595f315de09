// train.log: the writer's text reads back to the same log (identity in order, budget, facts, records with every
// double exactly, resumes, result); the reader refuses, naming the line, a missing tag, a gap in the records, a
// record of another unit and a truncated log; two logs are the same training exactly when their identities match,
// whatever their budgets, threads and records.
#include "learner/training/train_log.hpp"

// GCC 12 reports string concatenations as overlapping memcpy at -O3 (a false positive, GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wrestrict"
#pragma GCC diagnostic ignored "-Wstringop-overflow"
#endif

#include <gtest/gtest.h>

namespace {

learner::TrainLog example() {
  learner::TrainLog log;
  log.identity = {{"method", "gail"}, {"expert", "runs/my expert/sparse.csv"}, {"seed", "1"}};
  log.iterations = 50;
  log.threads = 2;
  log.facts = {{"expert_gap_points", "123"}};
  log.unit = "iteration";
  log.records = {{1, {{"return", 0.1}, {"kl", 1.0 / 3.0}}}, {2, {{"return", -2.5e-300}, {"kl", 0.0}}}};
  log.resumed_after = {1};
  log.result = {{"best_loss", 0.125}};
  return log;
}

std::string refusal(const std::string& text) {
  const kernel::Expected<learner::TrainLog> log = learner::parse_train_log(text, "m.train.log");
  return log.ok() ? "accepted" : log.error().message;
}

TEST(TrainLog, TheWritersTextReadsBackToTheSameLog) {
  const learner::TrainLog log = example();
  const std::string text = learner::format_train_log(log);
  EXPECT_EQ(text.rfind("imin-train-log 1\nmethod gail\nexpert runs/my expert/sparse.csv\nseed 1\niterations 50\n", 0),
            0u)
      << text;
  EXPECT_NE(text.find("\niteration 1 return 0.10000000000000001 kl 0.33333333333333331\nresumed 1\niteration 2 "),
            std::string::npos)
      << text;
  const learner::TrainLog back = learner::parse_train_log(text, "m.train.log").value();
  EXPECT_EQ(back.identity, log.identity);
  EXPECT_EQ(back.iterations, 50);
  EXPECT_EQ(back.threads, 2);
  EXPECT_EQ(back.facts, log.facts);
  ASSERT_EQ(back.records.size(), 2u);
  EXPECT_EQ(back.records[1].figures, log.records[1].figures);
  EXPECT_EQ(back.records[0].figures[1].second, 1.0 / 3.0);
  EXPECT_EQ(back.resumed_after, log.resumed_after);
  EXPECT_EQ(back.result, log.result);
  EXPECT_EQ(learner::format_train_log(back), text);
}

TEST(TrainLog, TheReaderRefusesNamingTheLine) {
  EXPECT_EQ(refusal("method gail\n"), "m.train.log: line 1: expected the format tag `imin-train-log 1`");
  const std::string head = "imin-train-log 1\nmethod gail\niterations 5\nthreads 1\n";
  EXPECT_EQ(refusal(head + "iteration 2 kl 0\n"), "m.train.log: line 5: expected iteration 1");
  EXPECT_EQ(refusal(head + "iteration 1 kl 0\nepoch 2 loss 1\n"),
            "m.train.log: line 6: expected `iteration ...`, the records' unit");
  EXPECT_EQ(refusal(head + "iteration 1 kl x\n"),
            "m.train.log: line 5: expected `<unit> <iteration> <name> <number> ...`");
  EXPECT_EQ(refusal("imin-train-log 1\nmethod gail\n"),
            "m.train.log: line 2: expected the `iterations` and `threads` lines (the log is truncated)");
  EXPECT_EQ(refusal(head + "iterations 0\n"), "m.train.log: line 5: expected `iterations <1 to 1000000>`");
}

TEST(TrainLog, TheSameTrainingIsTheSameIdentityWhateverTheBudget) {
  learner::TrainLog a = example(), b = example();
  b.iterations = 80;
  b.threads = 1;
  b.records.clear();
  EXPECT_TRUE(learner::same_training(a, b));
  b.identity[2].second = "2";
  EXPECT_FALSE(learner::same_training(a, b));
}

}  // namespace
