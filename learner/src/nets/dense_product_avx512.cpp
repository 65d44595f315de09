// The products with 8 doubles per vector, compiled for AVX512 (learner/CMakeLists.txt sets the flag on this
// file only; eigen_order_gemm calls it only when the processor has it).
#include "dense_product_lanes.hpp"

namespace learner::detail {

typedef double Lanes8 __attribute__((vector_size(64)));

void eigen_order_gemm_avx512(const GemmOperands& operands) { gemm_lanes<Lanes8, 8>(operands); }

}  // namespace learner::detail
