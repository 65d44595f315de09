// The products with 4 doubles per vector, compiled for AVX2 (learner/CMakeLists.txt sets the flag on this
// file only; eigen_order_gemm calls it only when the processor has it).
#include "dense_product_lanes.hpp"

namespace learner::detail {

typedef double Lanes4 __attribute__((vector_size(32)));

void eigen_order_gemm_avx2(const GemmOperands& operands) { gemm_lanes<Lanes4, 4>(operands); }

}  // namespace learner::detail
