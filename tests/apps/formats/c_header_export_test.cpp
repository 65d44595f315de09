// The C header exporter: the headers of a fixed float32 policy and of its int16 form are byte for byte what they were
// (a golden file of their sizes and canonical hashes; the kernels they carry come from nn/c_export/, whose code
// tests/nn/c_export_test.cpp checks against nn/), and another prefix renames every identifier of the kernel.
#include "formats/c_header_export.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "kernel/canonical_hash.hpp"
#include "learner/export/quantization_check.hpp"
#include "learner/nets/float_mlp.hpp"
#include "support/golden.hpp"

namespace {

// The policy of the golden headers: a 11-8-2 tanh network of seed 3 (scale 20 m/s), and its quantized form.
struct Policy {
  learner::FloatMlp f32 = learner::initial_mlp({11, 8, 2}, nn::Activation::tanh, 3, 1);
  learner::QuantizedMlp q16 = learner::quantize_over_its_box(f32.mlp()).value();
  nn::Model model(bool fixed) const {
    nn::Model m;
    m.layer_count = 2;
    m.output_scale = 20.0f;
    m.format = fixed ? nn::NumberFormat::q16 : nn::NumberFormat::float32;
    for (std::uint32_t k = 0; k < 2; ++k) {
      m.f32[k] = f32.mlp().layers[k];
      if (fixed) m.q16[k] = q16.layers[k];
    }
    return m;
  }
};

// "<name> <bytes> <canonical hash>" of a header.
std::string fingerprint(const std::string& name, const std::string& header) {
  kernel::CanonicalHasher hasher;
  hasher.add_bytes(header.data(), header.size());
  char hex[17];
  kernel::format_hash_hex(hasher.digest(), hex);
  return name + " " + std::to_string(header.size()) + " " + hex + "\n";
}

TEST(CHeaderExport, TheHeadersOfAFixedPolicyAreTheGoldenOnes) {
  const Policy p;
  const std::string f32 = imin_app::c_header(p.model(false), "imin_policy");
  const std::string q16 = imin_app::c_header(p.model(true), "imin_policy");
  imin_test::expect_matches_golden("export/headers.txt",
                                   fingerprint("policy_f32.h", f32) + fingerprint("policy_q16.h", q16));
  if (::testing::Test::HasFailure())
    std::printf("the float32 header:\n%s\nthe int16 header:\n%s\n", f32.c_str(), q16.c_str());
}

TEST(CHeaderExport, AnotherPrefixRenamesEveryIdentifierOfTheKernel) {
  const Policy p;
  for (const bool fixed : {false, true}) {
    const std::string header = imin_app::c_header(p.model(fixed), "roadside");
    EXPECT_EQ(header.find("imin_policy"), std::string::npos);
    EXPECT_NE(header.find("static inline void roadside_dense("), std::string::npos);
    EXPECT_NE(header.find("static inline void roadside_infer("), std::string::npos);
    EXPECT_NE(header.find("#ifndef ROADSIDE_H"), std::string::npos);
  }
}

}  // namespace
