// The forward product with 4 doubles per vector, compiled for AVX2 (learner/CMakeLists.txt sets the flag on
// this file only; dense_forward_product calls it only when the processor has it).
#include "dense_product_lanes.hpp"

namespace learner::detail {

typedef double Lanes4 __attribute__((vector_size(32)));

void dense_forward_avx2(const double* w, std::uint32_t outputs, std::uint32_t inputs, const double* x,
                         std::uint32_t batch, double* res, double* scratch) {
  dense_forward_lanes<Lanes4, 4>(w, outputs, inputs, x, batch, res, scratch);
}

}  // namespace learner::detail
