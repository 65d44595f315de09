// Writes models a user could bring that imin must refuse: a policy and training checkpoints whose networks take 10
// inputs instead of the 11 policy features (train, eval and simulate refuse them), and a confident policy whose Beta
// heads reach beyond Q3.12's range of 8 (`export --quantize int16` refuses it: its int16 action would differ).
//   <dir>/narrow.imn        a 10-32-32-2 float32 policy
//   <dir>/narrow_gail.ckpt  a GAIL checkpoint (policy, value, discriminator) for 10 features
//   <dir>/narrow_bc.ckpt    a BC checkpoint for 10 features
//   <dir>/confident.imn     a policy whose heads saturate Q3.12 (int16 export holds it since per-layer formats)
//   <dir>/steep.imn         a policy whose heads reach thousands (int16 export refuses it)
//   <dir>/diverged.imn      a policy whose heads overflow to infinity (its actions are NaN)
//   <dir>/nan_gail.ckpt     a GAIL checkpoint for 11 features whose policy weights are NaN
// Usage: make_problem_models <dir>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "hal/file.hpp"
#include "learner/nets/float_mlp.hpp"
#include "learner/training/checkpoint.hpp"
#include "nn/model_file.hpp"

namespace {

constexpr std::uint32_t kNarrow = 10;

bool write(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  const hal::FileResult result =
      hal::write_file_atomically(path.c_str(), reinterpret_cast<const char*>(bytes.data()), bytes.size());
  if (!result.ok) std::fprintf(stderr, "%s: cannot write: %s\n", path.c_str(), result.reason);
  return result.ok;
}

// A checkpoint of `method` (gail or bc) with networks for `features` inputs, made with seed 1, as the runner writes it.
learner::Checkpoint checkpoint(const std::string& method, std::uint32_t features = kNarrow) {
  learner::Checkpoint c;
  c.method = method;
  c.seed = 1;
  c.iteration = 1;
  const learner::TrainableMlp policy =
      learner::initial_trainable_mlp({features, 32, 32, 2}, nn::Activation::tanh, 1, 1);
  c.put_network("policy", policy);
  if (method == "gail") {
    const learner::TrainableMlp value =
        learner::initial_trainable_mlp({features, 32, 32, 1}, nn::Activation::tanh, 1, 2);
    const learner::TrainableMlp d =
        learner::initial_trainable_mlp({features + 1, 32, 32, 1}, nn::Activation::tanh, 1, 3);
    c.put_network("value", value);
    c.put_adam("value.adam", learner::Adam(value.parameter_count(), {}));
    c.put_stream("rollout_seeds", kernel::random::RandomStream(1, 3));
    c.put_stream("value.shuffle", kernel::random::RandomStream(1, 4));
    c.put_network("discriminator", d);
    c.put_adam("discriminator.adam", learner::Adam(d.parameter_count(), {}));
    c.put_stream("discriminator.shuffle", kernel::random::RandomStream(1, 6));
  } else {
    c.put_adam("policy.adam", learner::Adam(policy.parameter_count(), {}));
    c.put_stream("shuffle", kernel::random::RandomStream(1, 2));
  }
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fputs("usage: make_problem_models <dir>\n", stderr);
    return 2;
  }
  const std::string dir = argv[1];
  const learner::FloatMlp policy = learner::initial_mlp({kNarrow, 32, 32, 2}, nn::Activation::tanh, 11, 1);
  std::vector<std::uint8_t> bytes(nn::model_file_bytes(policy.mlp()));
  nn::write_model(policy.mlp(), 20.0f, bytes.data(), bytes.size());
  if (!write(dir + "/narrow.imn", bytes)) return 1;
  if (!write(dir + "/narrow_gail.ckpt", learner::encode_checkpoint(checkpoint("gail")))) return 1;
  if (!write(dir + "/narrow_bc.ckpt", learner::encode_checkpoint(checkpoint("bc")))) return 1;
  learner::FloatMlp confident = learner::initial_mlp({11, 32, 32, 2}, nn::Activation::tanh, 11, 1);
  confident.biases[2] = {12.0f, 3.0f};
  bytes.assign(nn::model_file_bytes(confident.mlp()), 0);
  nn::write_model(confident.mlp(), 20.0f, bytes.data(), bytes.size());
  if (!write(dir + "/confident.imn", bytes)) return 1;
  // A steep policy: output weights 3,000 times the initial ones, so that its heads' pre-activations reach thousands and
  // their format keeps few fractional bits; the hidden layers' table errors, times those weights, move its action.
  learner::FloatMlp steep = learner::initial_mlp({11, 32, 32, 2}, nn::Activation::tanh, 11, 1);
  for (float& w : steep.weights[2]) w *= 3000.0f;
  bytes.assign(nn::model_file_bytes(steep.mlp()), 0);
  nn::write_model(steep.mlp(), 20.0f, bytes.data(), bytes.size());
  if (!write(dir + "/steep.imn", bytes)) return 1;
  // A diverged policy: finite weights so large that its heads overflow to infinity, whose Beta mean is NaN.
  learner::FloatMlp diverged = learner::initial_mlp({11, 32, 32, 2}, nn::Activation::tanh, 11, 1);
  for (float& w : diverged.weights[2]) w = 3e38f;
  diverged.biases[2] = {3e38f, 3e38f};
  bytes.assign(nn::model_file_bytes(diverged.mlp()), 0);
  nn::write_model(diverged.mlp(), 20.0f, bytes.data(), bytes.size());
  if (!write(dir + "/diverged.imn", bytes)) return 1;
  // A GAIL checkpoint whose policy weights are NaN: training from it diverges at once.
  learner::Checkpoint nan_gail = checkpoint("gail", 11);
  learner::TrainableMlp nan_policy = nan_gail.find("policy")->network;
  nan_policy.parameters().setConstant(std::numeric_limits<double>::quiet_NaN());
  nan_gail.put_network("policy", nan_policy);
  if (!write(dir + "/nan_gail.ckpt", learner::encode_checkpoint(nan_gail))) return 1;
  return 0;
}
