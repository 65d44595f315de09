// Conjugate gradient for a symmetric positive definite system A x = b given only products A v (TRPO's Fisher
// system, DESIGN.md section 5: 10 iterations), in a fixed order of operations.
#pragma once

#include <Eigen/Core>
#include <functional>

namespace learner {

// What conjugate gradient did.
struct ConjugateGradientResult {
  Eigen::VectorXd x;
  int iterations = 0;          // products of A taken
  double residual_norm = 0.0;  // |b - A x| at the end
  Eigen::VectorXd residual;    // b - A x as the iteration carries it (so x^T A x = x^T b - x^T r, no product)
};

// Solves A x = b from x = 0 with at most `max_iterations` products of `apply` (A v), stopping early once the
// residual norm falls below `residual_tolerance`.
ConjugateGradientResult conjugate_gradient(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& apply,
                                           const Eigen::VectorXd& b, int max_iterations,
                                           double residual_tolerance = 1e-10);

}  // namespace learner
