// FeatureRows: an observation sink that keeps the observation features (kernel/observation_features.hpp) of every
// `every`-th driving point of a run, up to `limit` rows: the rows the quantizer calibrates on and the embedded
// checks run.
#pragma once

#include <cstddef>
#include <vector>

#include "kernel/observation.hpp"
#include "kernel/observation_features.hpp"

namespace learner {

class FeatureRows final : public kernel::ObservationSink {
 public:
  // Rows of `model`'s points, every `every`-th one, at most `limit`.
  FeatureRows(const kernel::Model& model, std::size_t every, std::size_t limit)
      : model_(model), every_(every == 0 ? 1 : every), limit_(limit) {}
  void on_point(const kernel::DensePoint& point) override {
    if (seen_++ % every_ != 0 || rows() >= limit_) return;
    float f[kernel::kFeatureCount];
    kernel::observation_features(model_, point, f);
    features.insert(features.end(), f, f + kernel::kFeatureCount);
  }
  void on_exit(std::uint32_t, std::int64_t, std::int64_t) override {}
  // Rows kept so far.
  std::size_t rows() const { return features.size() / kernel::kFeatureCount; }
  std::vector<float> features;  // rows x kernel::kFeatureCount

 private:
  const kernel::Model& model_;
  std::size_t every_;
  std::size_t limit_;
  std::size_t seen_ = 0;
};

}  // namespace learner
