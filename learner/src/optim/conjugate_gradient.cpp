#include "learner/optim/conjugate_gradient.hpp"

#include <cmath>

namespace learner {

ConjugateGradientResult conjugate_gradient(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& apply,
                                           const Eigen::VectorXd& b, int max_iterations, double residual_tolerance) {
  ConjugateGradientResult result;
  result.x = Eigen::VectorXd::Zero(b.size());
  Eigen::VectorXd r = b;
  Eigen::VectorXd p = r;
  double rr = r.dot(r);
  for (int k = 0; k < max_iterations && std::sqrt(rr) >= residual_tolerance; ++k) {
    const Eigen::VectorXd ap = apply(p);
    ++result.iterations;
    const double alpha = rr / p.dot(ap);
    result.x += alpha * p;
    r -= alpha * ap;
    const double next = r.dot(r);
    p = r + (next / rr) * p;
    rr = next;
  }
  result.residual_norm = std::sqrt(rr);
  result.residual = std::move(r);
  return result;
}

}  // namespace learner
