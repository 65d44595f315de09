// Writes the test policy the embedded check exports and runs: an 11-32-32-2 tanh MLP from the project RNG (seed
// 11), float32, speed scale 20 m/s. Usage: make_test_policy <out.imn>
#include <cstdio>
#include <vector>

#include "hal/file.hpp"
#include "learner/float_mlp.hpp"
#include "nn/model_file.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fputs("usage: make_test_policy <out.imn>\n", stderr);
    return 2;
  }
  learner::FloatMlp policy = learner::initial_mlp({11, 32, 32, 2}, nn::Activation::tanh, 11, 1);
  policy.biases[2] = {0.8f, 0.3f};
  std::vector<std::uint8_t> bytes(nn::model_file_bytes(policy.mlp()));
  nn::write_model(policy.mlp(), 20.0f, bytes.data(), bytes.size());
  const hal::FileResult result =
      hal::write_file_atomically(argv[1], reinterpret_cast<const char*>(bytes.data()), bytes.size());
  if (!result.ok) {
    std::fprintf(stderr, "%s: cannot write: %s\n", argv[1], result.reason);
    return 1;
  }
  return 0;
}
