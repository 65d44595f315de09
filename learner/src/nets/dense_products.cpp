#include "learner/nets/dense_products.hpp"

#include "dense_product_lanes.hpp"

namespace learner {
namespace detail {
#if defined(__x86_64__)
void dense_forward_sse2(const double*, std::uint32_t, std::uint32_t, const double*, std::uint32_t, double*, double*);
void dense_forward_avx2(const double*, std::uint32_t, std::uint32_t, const double*, std::uint32_t, double*, double*);
void dense_forward_avx512(const double*, std::uint32_t, std::uint32_t, const double*, std::uint32_t, double*,
                          double*);
#endif
}  // namespace detail

void dense_forward_product(nn::SimdLevel level, const double* w, std::uint32_t outputs, std::uint32_t inputs,
                           const double* x, std::uint32_t batch, double* res, double* scratch) {
  if (!nn::simd_level_available(level)) level = nn::SimdLevel::scalar;
  switch (level) {
#if defined(__x86_64__)
    case nn::SimdLevel::sse2: detail::dense_forward_sse2(w, outputs, inputs, x, batch, res, scratch); return;
    case nn::SimdLevel::avx2: detail::dense_forward_avx2(w, outputs, inputs, x, batch, res, scratch); return;
    case nn::SimdLevel::avx512: detail::dense_forward_avx512(w, outputs, inputs, x, batch, res, scratch); return;
#endif
    default: break;
  }
  typedef double V1 __attribute__((vector_size(8)));
  detail::dense_forward_lanes<V1, 1>(w, outputs, inputs, x, batch, res, scratch);
}

}  // namespace learner
