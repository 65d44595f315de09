// The gradient check of the learner's tests: the worst relative error of an analytic gradient against central
// differences of the loss in every parameter (step 1e-5; relative to max(|numeric|, 1e-4), so that components
// near zero are compared absolutely).
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace imin_test {

// Parameters where `mask` (when given) is 0 are skipped: fixed entries whose gradient is zeroed on purpose.
template <class Loss>
double worst_against_central_differences(Eigen::VectorXd& parameters, const Eigen::VectorXd& gradient, Loss loss,
                                         const Eigen::VectorXd* mask = nullptr) {
  double worst = 0.0;
  for (Eigen::Index p = 0; p < parameters.size(); ++p) {
    if (mask != nullptr && (*mask)[p] == 0.0) continue;
    const double keep = parameters[p];
    const double h = 1e-5;
    parameters[p] = keep + h;
    const double up = loss();
    parameters[p] = keep - h;
    const double down = loss();
    parameters[p] = keep;
    const double numeric = (up - down) / (2.0 * h);
    worst = std::fmax(worst, std::fabs(gradient[p] - numeric) / std::fmax(std::fabs(numeric), 1e-4));
  }
  return worst;
}

}  // namespace imin_test
