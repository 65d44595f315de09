#include "learner/optim/adam.hpp"

#include "elementary/exponential.hpp"

#include <cmath>

namespace learner {

Adam::Adam(std::size_t parameter_count, AdamOptions options)
    : options_(options),
      m_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(parameter_count))),
      v_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(parameter_count))) {}

void Adam::step(Eigen::VectorXd& parameters, const Eigen::VectorXd& gradient) {
  ++steps_;
  const double b1 = options_.beta1, b2 = options_.beta2;
  const double correction1 = 1.0 - elementary::power(b1, steps_);
  const double correction2 = 1.0 - elementary::power(b2, steps_);
  for (Eigen::Index i = 0; i < parameters.size(); ++i) {
    m_[i] = b1 * m_[i] + (1.0 - b1) * gradient[i];
    v_[i] = b2 * v_[i] + (1.0 - b2) * gradient[i] * gradient[i];
    const double m_hat = m_[i] / correction1;
    const double v_hat = v_[i] / correction2;
    parameters[i] -= options_.learning_rate * m_hat / (std::sqrt(v_hat) + options_.epsilon);
  }
}

void Adam::restore(std::uint64_t steps, const Eigen::VectorXd& first, const Eigen::VectorXd& second) {
  steps_ = steps;
  m_ = first;
  v_ = second;
}

}  // namespace learner
