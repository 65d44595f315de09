// Training checkpoints of named parts: a round trip keeps every bit of every kind of part; the decoder refuses,
// naming the field, a wrong magic, a flipped bit, the previous versions (3, and the calibrations' JSON), a truncated
// body, trailing bytes, an unknown part kind and a repeated name (those with a valid CRC, so that the field checks
// themselves are reached); restoring names a missing part, a part of another kind and another shape, and changes
// nothing then; a missing file names the path.
#include "learner/training/checkpoint.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "nn/model_file.hpp"

namespace {

learner::Checkpoint example() {
  learner::Checkpoint c;
  c.method = "gail";
  c.seed = 5;
  c.iteration = 17;
  c.put_network("policy", learner::initial_trainable_mlp({11, 8, 2}, nn::Activation::tanh, 1, 1));
  c.put_network("value", learner::initial_trainable_mlp({11, 8, 1}, nn::Activation::relu, 1, 2));
  learner::Adam adam(c.find("value")->network.parameter_count(), {});
  Eigen::VectorXd first = Eigen::VectorXd::LinSpaced(static_cast<Eigen::Index>(adam.first_moment().size()), -1.0, 1.0);
  adam.restore(42, first, first.cwiseAbs() * 1e-3);
  c.put_adam("value.adam", adam);
  c.put_stream("rollout_seeds", kernel::random::RandomStream(5, 3, 99));
  c.put_table("evaluations", 4, {1.0, 2.0, 3.0, 0.5, 4.0, 5.0, 6.0, 0.25});
  return c;
}

// `bytes` with its CRC recomputed, as a consistent but malformed file would have it.
std::vector<std::uint8_t> with_crc(std::vector<std::uint8_t> bytes) {
  const std::uint32_t crc = nn::crc32(bytes.data(), bytes.size() - 4);
  std::memcpy(bytes.data() + bytes.size() - 4, &crc, 4);
  return bytes;
}

std::string refusal(const std::vector<std::uint8_t>& bytes) {
  const kernel::Expected<learner::Checkpoint> c = learner::decode_checkpoint(bytes.data(), bytes.size());
  return c.ok() ? "accepted" : c.error().message;
}

// The offset of the first part's kind in example()'s bytes: magic, version, "gail", seed, iteration, count, "policy".
constexpr std::size_t kFirstKind = 4 + 4 + (4 + 4) + 8 + 8 + 4 + (4 + 6);

TEST(Checkpoint, ARoundTripKeepsEveryBitOfEveryKindOfPart) {
  const learner::Checkpoint c = example();
  const std::vector<std::uint8_t> bytes = learner::encode_checkpoint(c);
  const kernel::Expected<learner::Checkpoint> back = learner::decode_checkpoint(bytes.data(), bytes.size());
  ASSERT_TRUE(back.ok()) << back.error().message;
  const learner::Checkpoint& b = back.value();
  EXPECT_EQ(b.method, "gail");
  EXPECT_EQ(b.seed, 5u);
  EXPECT_EQ(b.iteration, 17u);
  ASSERT_EQ(b.parts.size(), 5u);
  EXPECT_EQ(b.find("policy")->network.parameters(), c.find("policy")->network.parameters());
  EXPECT_EQ(b.find("value")->network.layers()[0].activation, nn::Activation::relu);
  EXPECT_EQ(b.find("value.adam")->adam_steps, 42u);
  EXPECT_EQ(b.find("value.adam")->adam_second, c.find("value.adam")->adam_second);
  EXPECT_EQ(b.find("rollout_seeds")->stream, kernel::random::RandomStream(5, 3, 99));
  EXPECT_EQ(b.table("evaluations", 4).value(), c.find("evaluations")->values);
  EXPECT_EQ(learner::encode_checkpoint(b), bytes);
}

TEST(Checkpoint, TheDecoderRefusesDamageAndThePreviousFormatsNamingWhatIsWrong) {
  const std::vector<std::uint8_t> good = learner::encode_checkpoint(example());
  std::vector<std::uint8_t> b = good;
  b[0] = 'X';
  EXPECT_EQ(refusal(b), "not an imin training checkpoint (magic IMCK)");
  b = good;
  b[100] ^= 4;
  EXPECT_EQ(refusal(b), "CRC-32 mismatch: the checkpoint is damaged");
  b = good;
  b[4] = 3;
  EXPECT_EQ(refusal(with_crc(b)), "version 3 (one layout shaped for TRPO); expected 4: start over with --fresh");
  const std::string json = R"({"format": "imin-calibration-checkpoint", "version": 1})";
  EXPECT_EQ(refusal(std::vector<std::uint8_t>(json.begin(), json.end())),
            "a calibration checkpoint of the JSON format (before every method shared one format); expected IMCK "
            "version 4: start over with --fresh");
  b = good;
  b[8] = 0;  // the method name's length
  EXPECT_EQ(refusal(with_crc(b)), "method: 0 characters; expected 1 to 32");
  b = good;
  b.erase(b.end() - 40, b.end() - 4);  // into the table's values
  EXPECT_EQ(refusal(with_crc(b)), "evaluations: 2 rows; the file holds at most 0");
  b = good;
  b.resize(kFirstKind + 200);  // into the policy's parameters
  b.resize(b.size() + 4);
  EXPECT_EQ(refusal(with_crc(b)).rfind("truncated at policy parameters", 0), 0u) << refusal(with_crc(b));
  b = good;
  b.insert(b.end() - 4, 8, 0);
  EXPECT_EQ(refusal(with_crc(b)), "8 bytes after the last field; expected the CRC-32");
  b = good;
  b[kFirstKind] = 9;
  EXPECT_EQ(refusal(with_crc(b)), "policy: kind 9; expected 1 (network), 2 (Adam), 3 (stream) or 4 (table)");
  b = good;
  b[kFirstKind + 8] = 0;  // the policy's first layer: 0 inputs (after its kind and layer count)
  EXPECT_EQ(refusal(with_crc(b)).rfind("policy layer 0: 0 inputs", 0), 0u) << refusal(with_crc(b));
  learner::Checkpoint twice = example();
  twice.parts.push_back(twice.parts.front());
  EXPECT_EQ(refusal(learner::encode_checkpoint(twice)), "part 5: a second part named 'policy'");
}

TEST(Checkpoint, ARestoreNamesTheMissingOrMismatchedPartAndChangesNothingThen) {
  const learner::Checkpoint c = example();
  learner::TrainableMlp policy = learner::initial_trainable_mlp({11, 8, 2}, nn::Activation::tanh, 9, 1);
  ASSERT_TRUE(c.restore_network("policy", policy).ok());
  EXPECT_EQ(policy.parameters(), c.find("policy")->network.parameters());
  learner::TrainableMlp wide = learner::initial_trainable_mlp({12, 8, 2}, nn::Activation::tanh, 9, 1);
  const Eigen::VectorXd kept = wide.parameters();
  EXPECT_EQ(c.restore_network("policy", wide).error().message,
            "the checkpoint's policy takes 11 inputs; this run's are 12");
  EXPECT_EQ(wide.parameters(), kept);
  EXPECT_EQ(c.restore_network("discriminator", wide).error().message, "the checkpoint has no network 'discriminator'");
  EXPECT_EQ(c.restore_network("rollout_seeds", wide).error().message,
            "the checkpoint's 'rollout_seeds' is a random stream; expected a network");
  learner::Adam small(3, {});
  EXPECT_EQ(c.restore_adam("value.adam", small).error().message,
            "the checkpoint's value.adam has 105 moments; this run's has 3");
  EXPECT_EQ(c.table("evaluations", 3).error().message, "the checkpoint's evaluations has 4 columns; expected 3");
}

TEST(Checkpoint, ALayerMismatchNamesTheInputCountFirst) {
  const learner::TrainableMlp run = learner::initial_trainable_mlp({11, 8, 2}, nn::Activation::tanh, 1, 1);
  const learner::TrainableMlp wide = learner::initial_trainable_mlp({12, 8, 2}, nn::Activation::tanh, 1, 1);
  const learner::TrainableMlp deep = learner::initial_trainable_mlp({11, 8, 8, 2}, nn::Activation::tanh, 1, 1);
  EXPECT_EQ(learner::layer_mismatch(run, run, "policy"), "");
  EXPECT_EQ(learner::layer_mismatch(wide, run, "policy"), "the checkpoint's policy takes 12 inputs; this run's are 11");
  EXPECT_EQ(learner::layer_mismatch(deep, run, "policy"), "the checkpoint's policy has 3 layers; this run's has 2");
  EXPECT_EQ(learner::layer_mismatch(learner::TrainableMlp(), run, "value network"),
            "the checkpoint has no value network; this run needs one");
}

TEST(Checkpoint, AMissingFileNamesThePath) {
  const kernel::Expected<learner::Checkpoint> c = learner::load_checkpoint("/nonexistent/run.ckpt");
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().message.rfind("/nonexistent/run.ckpt: ", 0), 0u) << c.error().message;
}

}  // namespace
