#include "learner/optim/adam.hpp"

#include "elementary/exponential.hpp"

#include <cmath>

namespace learner {

Adam::Adam(std::size_t parameter_count, AdamOptions options)
    : options_(options),
      m_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(parameter_count))),
      v_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(parameter_count))) {}

namespace {

// One Adam update of n parameters, element by element: GCC's vectorised copies for AVX-512 and AVX2 (chosen at load
// time, `target_clones`) compute each element exactly as the plain copy, so every processor gives the same bits.
// (learner/CMakeLists.txt builds this file with -fno-math-errno: sqrt is correctly rounded either way, and without
// errno GCC can vectorise it.)
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void adam_update(double* __restrict parameters, const double* __restrict gradient, double* __restrict m,
                 double* __restrict v, std::size_t n, double b1, double b2, double correction1, double correction2,
                 double learning_rate, double epsilon) {
  for (std::size_t i = 0; i < n; ++i) {
    m[i] = b1 * m[i] + (1.0 - b1) * gradient[i];
    v[i] = b2 * v[i] + (1.0 - b2) * gradient[i] * gradient[i];
    const double m_hat = m[i] / correction1;
    const double v_hat = v[i] / correction2;
    parameters[i] -= learning_rate * m_hat / (std::sqrt(v_hat) + epsilon);
  }
}

}  // namespace

void Adam::step(Eigen::VectorXd& parameters, const Eigen::VectorXd& gradient) {
  ++steps_;
  const double b1 = options_.beta1, b2 = options_.beta2;
  const double correction1 = 1.0 - elementary::power(b1, steps_);
  const double correction2 = 1.0 - elementary::power(b2, steps_);
  adam_update(parameters.data(), gradient.data(), m_.data(), v_.data(), static_cast<std::size_t>(parameters.size()), b1,
              b2, correction1, correction2, options_.learning_rate, options_.epsilon);
}

void Adam::restore(std::uint64_t steps, const Eigen::VectorXd& first, const Eigen::VectorXd& second) {
  steps_ = steps;
  m_ = first;
  v_ = second;
}

}  // namespace learner
