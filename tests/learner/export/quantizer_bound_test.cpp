// The quantizer's guaranteed action-error bound, attacked: for a policy and for networks whose large weights
// reach far beyond Q3.12's range (and whose formats, chosen from 200 points of the box, may saturate elsewhere in
// it), no input of the box the bound was computed for may give a larger
// |fixed-point action - float action|. Inputs tried: every corner of the box, its centre, uniform samples, and a
// search that climbs the action error from many starts. The activation-table errors the bound uses are measured
// from nn/'s tables, and must be the ones tests/nn/activation_test.cpp documents.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "kernel/random/random_stream.hpp"
#include "kernel/random/samplers.hpp"
#include "learner/export/quantizer.hpp"
#include "learner/nets/float_mlp.hpp"
#include "nn/beta_head.hpp"

namespace {

// |fixed - float| of the Beta mean action at one input.
class ActionError {
 public:
  ActionError(const nn::MlpF32& mlp, const learner::QuantizedMlp& fixed)
      : f_(mlp),
        q_(fixed.mlp()),
        scratch_(nn::scratch_elements(f_, 1)),
        scratch_q_(nn::scratch_elements(q_, 1)),
        in_q_(mlp.layers[0].inputs) {}
  double operator()(const std::vector<float>& x) {
    float out[2];
    std::int16_t out_q[2];
    nn::forward(f_, x.data(), 1, out, scratch_.data());
    for (std::size_t i = 0; i < x.size(); ++i) in_q_[i] = nn::to_fixed(x[i], q_.input_frac_bits());
    nn::forward(q_, in_q_.data(), 1, out_q, scratch_q_.data());
    return std::fabs(nn::beta_head(out[0], out[1]).mean -
                     nn::beta_mean_q15(out_q[0], out_q[1], q_.output_frac_bits()) / 32768.0);
  }

 private:
  nn::MlpF32 f_;
  nn::MlpQ16 q_;
  std::vector<float> scratch_;
  std::vector<std::int16_t> scratch_q_;
  std::vector<std::int16_t> in_q_;
};

struct Attack {
  double bound = 0.0;
  double worst_corner = 0.0;
  double worst_sample = 0.0;
  double worst_search = 0.0;
  double worst() const { return std::max({worst_corner, worst_sample, worst_search}); }
};

// The box's two corners and `count` uniform points of it, as the quantizer's box points.
std::vector<float> box_points(const std::vector<float>& lo, const std::vector<float>& hi, std::size_t count,
                              std::uint64_t seed) {
  std::vector<float> points = lo;
  points.insert(points.end(), hi.begin(), hi.end());
  kernel::random::RandomStream stream(seed, 3);
  for (std::size_t r = 0; r < count; ++r) {
    for (std::size_t i = 0; i < lo.size(); ++i) {
      points.push_back(static_cast<float>(lo[i] + (hi[i] - lo[i]) * kernel::random::uniform01(stream)));
    }
  }
  return points;
}

// Quantizes with formats chosen from 200 points of the box [lo, hi], computes the bound over the box (its two
// corners given as the input set) and attacks it; every input tried is checked against the bound.
Attack attack(const learner::FloatMlp& net, const std::vector<float>& lo, const std::vector<float>& hi,
              std::uint64_t seed) {
  const std::size_t width = lo.size();
  std::vector<float> corners = lo;
  corners.insert(corners.end(), hi.begin(), hi.end());
  const learner::QuantizedMlp fixed = learner::quantize(net.mlp(), box_points(lo, hi, 200, seed), {}, true).value();
  EXPECT_EQ(fixed.layers.size(), net.layers.size());
  const learner::QuantizationReport report = learner::report_quantization(net.mlp(), fixed, corners);
  Attack a;
  a.bound = report.action_error_bound;
  ActionError error(net.mlp(), fixed);
  auto check = [&](const std::vector<float>& x, double& worst, const char* how) {
    const double e = error(x);
    worst = std::max(worst, e);
    if (e > a.bound) {
      ADD_FAILURE() << how << ": action error " << e << " above the bound " << a.bound << " at x[0] = " << x[0];
    }
    return e;
  };
  // Every corner (2^width) and the centre.
  std::vector<float> x(width);
  for (std::uint32_t mask = 0; mask < (1u << width); ++mask) {
    for (std::size_t i = 0; i < width; ++i) x[i] = (mask >> i) & 1u ? hi[i] : lo[i];
    check(x, a.worst_corner, "corner");
  }
  for (std::size_t i = 0; i < width; ++i) x[i] = 0.5f * (lo[i] + hi[i]);
  check(x, a.worst_corner, "centre");
  // Uniform samples.
  kernel::random::RandomStream stream(seed, 1);
  auto uniform_in_box = [&](std::vector<float>& into) {
    for (std::size_t i = 0; i < width; ++i) {
      into[i] = static_cast<float>(lo[i] + (hi[i] - lo[i]) * kernel::random::uniform01(stream));
    }
  };
  for (int s = 0; s < 4000; ++s) {
    uniform_in_box(x);
    check(x, a.worst_sample, "sample");
  }
  // Search: from 48 starts, 250 proposals each that move one or all coordinates, kept when the error does not
  // fall; the step shrinks as the climb goes on.
  for (int start = 0; start < 48; ++start) {
    uniform_in_box(x);
    double current = check(x, a.worst_search, "search");
    std::vector<float> y(width);
    for (int step = 0; step < 250; ++step) {
      const double size = 0.5 * std::pow(0.02, step / 250.0);
      y = x;
      const bool all = kernel::random::uniform01(stream) < 0.3;
      const std::size_t pick = static_cast<std::size_t>(kernel::random::uniform01(stream) * width) % width;
      for (std::size_t i = 0; i < width; ++i) {
        if (!all && i != pick) continue;
        const double moved = y[i] + size * (hi[i] - lo[i]) * (2.0 * kernel::random::uniform01(stream) - 1.0);
        y[i] = static_cast<float>(std::clamp(moved, static_cast<double>(lo[i]), static_cast<double>(hi[i])));
      }
      const double e = check(y, a.worst_search, "search");
      if (e >= current) {
        current = e;
        x = y;
      }
    }
  }
  return a;
}

void report(const char* name, const Attack& a) {
  std::printf(
      "%s: bound %.3e; worst action error found: corners %.3e, samples %.3e, search %.3e (%.1f%% of the bound)\n", name,
      a.bound, a.worst_corner, a.worst_sample, a.worst_search, 100.0 * a.worst() / a.bound);
}

// A policy-shaped network with biases and a Beta head offset, as the policy tests use.
learner::FloatMlp policy_net(nn::Activation hidden, std::uint64_t seed, float weight_scale, float bias_scale) {
  learner::FloatMlp net = learner::initial_mlp({11, 32, 32, 2}, hidden, seed, 1);
  kernel::random::RandomStream stream(seed, 2);
  for (std::size_t k = 0; k < net.weights.size(); ++k) {
    for (float& w : net.weights[k]) w *= weight_scale;
    for (float& b : net.biases[k]) b = static_cast<float>(bias_scale * (2.0 * kernel::random::uniform01(stream) - 1.0));
  }
  return net;
}

TEST(QuantizerBound, TableErrorsAreMeasuredFromTheTables) {
  // The documented worst errors (tests/nn/activation_test.cpp), in units of 2^-14 (tanh, sigmoid) and 2^-12
  // (softplus), against double precision without clamping to int16.
  EXPECT_NEAR(learner::activation_table_error(nn::Activation::tanh, 14) * 16384.0, 2.5, 0.5);
  EXPECT_NEAR(learner::activation_table_error(nn::Activation::sigmoid, 14) * 16384.0, 0.75, 0.25);
  EXPECT_NEAR(learner::activation_table_error(nn::Activation::softplus) * 4096.0, 2.5, 0.5);
  EXPECT_EQ(learner::activation_table_error(nn::Activation::relu), 0.0);
  EXPECT_EQ(learner::activation_table_error(nn::Activation::identity), 0.0);
}

TEST(QuantizerBound, HoldsEverywhereInThePolicyObservationBox) {
  // The observation box of kernel/observation_features.hpp: interval 1, speeds / 20 in [0, 1.5], distances /
  // 1000 in [0, 1], flags in [0, 1].
  const std::vector<float> lo(11, 0.0f);
  const std::vector<float> hi = {1.0f, 1.5f, 1.0f, 1.5f, 1.0f, 1.0f, 1.0f, 1.0f, 1.0f, 1.5f, 1.0f};
  std::vector<float> lo_interval = lo;
  lo_interval[0] = 1.0f;
  const Attack a = attack(policy_net(nn::Activation::tanh, 5, 1.0f, 0.2f), lo_interval, hi, 5);
  report("policy, observation box", a);
  EXPECT_LT(a.bound, 0.05) << "a bound this loose says nothing";
}

TEST(QuantizerBound, HoldsForEveryActivationOnAWideBox) {
  const std::vector<float> lo(11, -1.5f), hi(11, 1.5f);
  for (const nn::Activation kind :
       {nn::Activation::tanh, nn::Activation::sigmoid, nn::Activation::relu, nn::Activation::softplus}) {
    const Attack a = attack(policy_net(kind, 7 + static_cast<int>(kind), 1.0f, 0.3f), lo, hi, 17);
    char name[64];
    std::snprintf(name, sizeof name, "activation %d, box [-1.5, 1.5]", static_cast<int>(kind));
    report(name, a);
    // Bounded activations keep the interval bounds tight enough for a useful guarantee; ReLU and softplus let the
    // intervals grow layer by layer, so their bound over this box exceeds 1 and guarantees nothing (it still holds).
    if (kind == nn::Activation::tanh || kind == nn::Activation::sigmoid) {
      EXPECT_LT(a.bound, 0.05) << name;
    }
  }
}

TEST(QuantizerBound, HoldsForLargeWeightsThatSaturate) {
  // Weights 6x the usual initialisation and biases up to 3 drive the pre-activations far past Q3.12's +-8, and
  // one input past it too, so every saturation path of the fixed-point forward pass is taken.
  std::vector<float> lo(11, -2.0f), hi(11, 2.0f);
  lo[3] = -12.0f;
  hi[3] = 12.0f;
  for (const nn::Activation kind : {nn::Activation::tanh, nn::Activation::sigmoid, nn::Activation::relu}) {
    const learner::FloatMlp net = policy_net(kind, 31 + static_cast<int>(kind), 6.0f, 3.0f);
    const learner::QuantizedMlp fixed = learner::quantize(net.mlp(), box_points(lo, hi, 200, 29), {}, true).value();
    std::vector<float> corners = lo;
    corners.insert(corners.end(), hi.begin(), hi.end());
    const learner::QuantizationReport r = learner::report_quantization(net.mlp(), fixed, corners);
    double widest = 0.0;
    for (const learner::LayerQuantization& layer : r.layers) widest = std::max(widest, layer.pre_activation_bound);
    EXPECT_GT(widest, 8.0) << "the network does not saturate";
    const Attack a = attack(net, lo, hi, 29);
    char name[64];
    std::snprintf(name, sizeof name, "activation %d, weights x6, saturating (|z| <= %.0f)", static_cast<int>(kind),
                  widest);
    report(name, a);
  }
}

}  // namespace
