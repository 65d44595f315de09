// Adam (Kingma and Ba, 2015) over a flat parameter vector, with the state a checkpoint needs (both moments and the
// step count) so that a resumed optimisation continues bit for bit.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace learner {

// Adam's settings; the defaults are the paper's value-function settings (DESIGN.md section 5: learning rate 1e-3).
struct AdamOptions {
  double learning_rate = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-8;
};

// Adam's state for one parameter vector.
class Adam {
 public:
  Adam() = default;
  // State for `parameter_count` parameters, all moments zero.
  Adam(std::size_t parameter_count, AdamOptions options);
  // One descent step on `parameters` along the loss gradient `gradient` (same size).
  void step(Eigen::VectorXd& parameters, const Eigen::VectorXd& gradient);
  // Steps taken, and the first and second moment estimates (for checkpoints).
  std::uint64_t steps() const { return steps_; }
  const Eigen::VectorXd& first_moment() const { return m_; }
  const Eigen::VectorXd& second_moment() const { return v_; }
  // Restores the state written by a checkpoint.
  void restore(std::uint64_t steps, const Eigen::VectorXd& first, const Eigen::VectorXd& second);
  const AdamOptions& options() const { return options_; }

 private:
  AdamOptions options_;
  Eigen::VectorXd m_;
  Eigen::VectorXd v_;
  std::uint64_t steps_ = 0;
};

}  // namespace learner
