// The products with 2 doubles per vector, compiled for SSE2 (learner/CMakeLists.txt sets the flag on this
// file only; eigen_order_gemm calls it only when the processor has it).
#include "dense_product_lanes.hpp"

namespace learner::detail {

typedef double Lanes2 __attribute__((vector_size(16)));

void eigen_order_gemm_sse2(const GemmOperands& operands) { gemm_lanes<Lanes2, 2>(operands); }

}  // namespace learner::detail
