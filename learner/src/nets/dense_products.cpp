#include "learner/nets/dense_products.hpp"

#include "dense_product_lanes.hpp"

namespace learner {
namespace detail {
#if defined(__x86_64__)
void eigen_order_gemm_sse2(const GemmOperands& operands);
void eigen_order_gemm_avx2(const GemmOperands& operands);
void eigen_order_gemm_avx512(const GemmOperands& operands);
#endif
}  // namespace detail

void eigen_order_gemm(nn::SimdLevel level, const GemmOperands& operands) {
  if (!nn::simd_level_available(level)) level = nn::SimdLevel::scalar;
  switch (level) {
#if defined(__x86_64__)
    case nn::SimdLevel::sse2:
      detail::eigen_order_gemm_sse2(operands);
      return;
    case nn::SimdLevel::avx2:
      detail::eigen_order_gemm_avx2(operands);
      return;
    case nn::SimdLevel::avx512:
      detail::eigen_order_gemm_avx512(operands);
      return;
#endif
    default:
      break;
  }
  typedef double V1 __attribute__((vector_size(8)));
  detail::gemm_lanes<V1, 1>(operands);
}

}  // namespace learner
