// The dense layers' matrix products of TrainableMlp in Eigen 3.4's own summation order, on SIMD lanes (issue 30).
// The learner is built with EIGEN_DONT_VECTORIZE and fixed cache sizes (trainable_mlp.hpp), so Eigen's scalar
// products have one order per result element, documented here and reproduced exactly: the kernels give Eigen's
// bits on every SIMD level, so they change no trained model, table or golden.
//
// Eigen's order for res (rows x cols) = A (rows x depth) * B (depth x cols) when it runs a GEMM (rows, cols,
// depth >= 2 and rows + cols + depth >= 20; Eigen/src/Core/products/GeneralBlockPanelKernel.h with mr = 1, nr = 4,
// pk = 8): the depth, rows and columns are blocked by kc, mc, nc (Eigen::internal::computeProductBlockingSizes); in
// each block a result element whose column is among the block's first 4 x floor(nc' / 4) columns sums its first
// kc' & ~7 products with the even ones in one accumulator and the odd ones in another (both from 0), adds the two,
// then the remaining products in order; an element of the block's last nc' % 4 columns sums all kc' in order from
// 0; the element is then res + that sum, block after block (res is 0 first for an assignment). A product with a row
// or a column of one (a GEMV), a depth of one (an outer product) or a small size (coefficient by coefficient) has
// other orders: callers keep Eigen for those (gemm_applies).
#pragma once

#include <cstdint>

#include "nn/mlp.hpp"

namespace learner {

// One product res (rows x cols, column-major, leading dimension rows) = or += A B, with A(r, k) = a[k lda + r]
// (contiguous in r) and B(k, c) = b[c ldb_c + k ldb_k].
struct GemmOperands {
  std::uint32_t rows = 0, cols = 0, depth = 0;
  const double* a = nullptr;
  std::size_t lda = 0;
  const double* b = nullptr;
  std::size_t ldb_k = 0, ldb_c = 0;
  double* res = nullptr;
  bool accumulate = false;  // += (noalias() +=) rather than = (noalias() =)
};

// Whether Eigen computes a product of these sizes as the GEMM documented above.
inline bool gemm_applies(std::uint32_t rows, std::uint32_t cols, std::uint32_t depth) {
  return rows >= 2 && cols >= 2 && depth >= 2 && rows + cols + depth >= 20;
}

// The product in Eigen's GEMM order on `level`'s lanes (an unavailable level runs the scalar kernel).
void eigen_order_gemm(nn::SimdLevel level, const GemmOperands& operands);

}  // namespace learner
