// Training checkpoints: a round trip keeps every bit; the decoder refuses, naming the field, a wrong magic, a
// flipped bit, a wrong version, a truncated body and trailing bytes (the last three with a valid CRC, so that the
// field checks themselves are reached); a missing file names the path.
#include "learner/training/checkpoint.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "nn/model_file.hpp"

namespace {

learner::TrainingCheckpoint example() {
  learner::TrainingCheckpoint c;
  c.method = "gail";
  c.iteration = 17;
  c.policy = learner::initial_trainable_mlp({11, 8, 2}, nn::Activation::tanh, 1, 1);
  c.value = learner::initial_trainable_mlp({11, 8, 1}, nn::Activation::relu, 1, 2);
  c.adam_steps = 42;
  c.adam_first = Eigen::VectorXd::LinSpaced(static_cast<Eigen::Index>(c.value.parameter_count()), -1.0, 1.0);
  c.adam_second = c.adam_first.cwiseAbs() * 1e-3;
  c.rollout_seeds = kernel::random::RandomStream(5, 3, 99);
  c.shuffle = kernel::random::RandomStream(5, 4, 1234);
  learner::AuxiliaryNetwork d;
  d.network = learner::initial_trainable_mlp({12, 4, 1}, nn::Activation::tanh, 1, 3);
  d.adam_steps = 7;
  d.adam_first = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(d.network.parameter_count()), 0.25);
  d.adam_second = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(d.network.parameter_count()), 0.5);
  d.stream = kernel::random::RandomStream(5, 9, 77);
  c.auxiliary.push_back(d);
  return c;
}

// `bytes` with its CRC recomputed, as a consistent but malformed file would have it.
std::vector<std::uint8_t> with_crc(std::vector<std::uint8_t> bytes) {
  const std::uint32_t crc = nn::crc32(bytes.data(), bytes.size() - 4);
  std::memcpy(bytes.data() + bytes.size() - 4, &crc, 4);
  return bytes;
}

std::string refusal(const std::vector<std::uint8_t>& bytes) {
  const kernel::Expected<learner::TrainingCheckpoint> c = learner::decode_checkpoint(bytes.data(), bytes.size());
  return c.ok() ? "accepted" : c.error().message;
}

TEST(TrainingCheckpoint, ARoundTripKeepsEveryBit) {
  const learner::TrainingCheckpoint c = example();
  const std::vector<std::uint8_t> bytes = learner::encode_checkpoint(c);
  const kernel::Expected<learner::TrainingCheckpoint> back = learner::decode_checkpoint(bytes.data(), bytes.size());
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back.value().method, "gail");
  EXPECT_EQ(back.value().iteration, 17u);
  EXPECT_EQ(back.value().policy.parameters(), c.policy.parameters());
  EXPECT_EQ(back.value().value.parameters(), c.value.parameters());
  EXPECT_EQ(back.value().value.layers()[0].activation, nn::Activation::relu);
  EXPECT_EQ(back.value().adam_steps, 42u);
  EXPECT_EQ(back.value().adam_first, c.adam_first);
  EXPECT_EQ(back.value().adam_second, c.adam_second);
  EXPECT_EQ(back.value().rollout_seeds, c.rollout_seeds);
  EXPECT_EQ(back.value().shuffle, c.shuffle);
  ASSERT_EQ(back.value().auxiliary.size(), 1u);
  EXPECT_EQ(back.value().auxiliary[0].network.parameters(), c.auxiliary[0].network.parameters());
  EXPECT_EQ(back.value().auxiliary[0].adam_steps, 7u);
  EXPECT_EQ(back.value().auxiliary[0].adam_second, c.auxiliary[0].adam_second);
  EXPECT_EQ(back.value().auxiliary[0].stream, c.auxiliary[0].stream);
  EXPECT_EQ(learner::encode_checkpoint(back.value()), bytes);
}

TEST(TrainingCheckpoint, TheDecoderRefusesDamageNamingWhatIsWrong) {
  const std::vector<std::uint8_t> good = learner::encode_checkpoint(example());
  std::vector<std::uint8_t> b = good;
  b[0] = 'X';
  EXPECT_EQ(refusal(b), "not an imin training checkpoint (magic IMCK)");
  b = good;
  b[100] ^= 4;
  EXPECT_EQ(refusal(b), "CRC-32 mismatch: the checkpoint is damaged");
  b = good;
  b[4] = 9;
  EXPECT_EQ(refusal(with_crc(b)), "version 9; expected 3");
  b = good;
  b[8] = 0;  // the method name's length
  EXPECT_EQ(refusal(with_crc(b)), "method: 0 characters; expected 1 to 32");
  b = good;
  b.erase(b.end() - 40, b.end() - 4);
  EXPECT_EQ(refusal(with_crc(b)).rfind("truncated at ", 0), 0u) << refusal(with_crc(b));
  b = good;
  b.insert(b.end() - 4, 8, 0);
  EXPECT_EQ(refusal(with_crc(b)), "8 bytes after the last field; expected the CRC-32");
  b = good;
  b[28] = 0;  // the policy's first layer: 0 inputs (after magic, version, "gail" and the iteration)
  b[29] = 0;
  EXPECT_EQ(refusal(with_crc(b)).rfind("policy layer 0: 0 inputs", 0), 0u) << refusal(with_crc(b));
}

TEST(TrainingCheckpoint, AMethodWithoutAValueFunctionKeepsThePolicysAdamState) {
  learner::TrainingCheckpoint c;
  c.method = "bc";
  c.iteration = 3;
  c.policy = learner::initial_trainable_mlp({11, 8, 2}, nn::Activation::tanh, 1, 1);
  c.adam_steps = 9;
  c.adam_first = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(c.policy.parameter_count()), 0.125);
  c.adam_second = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(c.policy.parameter_count()), 0.5);
  const std::vector<std::uint8_t> bytes = learner::encode_checkpoint(c);
  const kernel::Expected<learner::TrainingCheckpoint> back = learner::decode_checkpoint(bytes.data(), bytes.size());
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back.value().method, "bc");
  EXPECT_TRUE(back.value().value.layers().empty());
  EXPECT_EQ(back.value().adam_first, c.adam_first);
  EXPECT_EQ(back.value().adam_second, c.adam_second);
  EXPECT_EQ(learner::encode_checkpoint(back.value()), bytes);
}

TEST(TrainingCheckpoint, ALayerMismatchNamesTheInputCountFirst) {
  const learner::TrainableMlp run = learner::initial_trainable_mlp({11, 8, 2}, nn::Activation::tanh, 1, 1);
  const learner::TrainableMlp wide = learner::initial_trainable_mlp({12, 8, 2}, nn::Activation::tanh, 1, 1);
  const learner::TrainableMlp deep = learner::initial_trainable_mlp({11, 8, 8, 2}, nn::Activation::tanh, 1, 1);
  EXPECT_EQ(learner::layer_mismatch(run, run, "policy"), "");
  EXPECT_EQ(learner::layer_mismatch(wide, run, "policy"), "the checkpoint's policy takes 12 inputs; this run's are 11");
  EXPECT_EQ(learner::layer_mismatch(deep, run, "policy"), "the checkpoint's policy has 3 layers; this run's has 2");
  EXPECT_EQ(learner::layer_mismatch(learner::TrainableMlp(), run, "value network"),
            "the checkpoint has no value network; this run needs one");
}

TEST(TrainingCheckpoint, AMissingFileNamesThePath) {
  const kernel::Expected<learner::TrainingCheckpoint> c = learner::load_checkpoint("/nonexistent/run.ckpt");
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().message.rfind("/nonexistent/run.ckpt: ", 0), 0u) << c.error().message;
}

}  // namespace
