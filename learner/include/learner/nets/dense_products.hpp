// The dense layers' matrix products of TrainableMlp in Eigen 3.4's own summation order, on SIMD lanes (issue 30).
// The learner is built with EIGEN_DONT_VECTORIZE and fixed cache sizes (trainable_mlp.hpp), so Eigen's scalar
// products have one order per result element, documented here and reproduced exactly: the kernels give Eigen's
// bits on every SIMD level, so they change no trained model, table or golden.
//
// Eigen's order for res (rows x cols) = A (rows x depth) * B (depth x cols), rows, cols >= 2, rows + cols + depth
// >= 20 (a GEMM; Eigen/src/Core/products/GeneralBlockPanelKernel.h with mr = 1, nr = 4, pk = 8): the depth, rows
// and columns are blocked by kc, mc, nc (Eigen::internal::computeProductBlockingSizes); in each block a result
// element whose column is among the block's first 4 x floor(nc' / 4) columns sums its first kc' & ~7 products with
// the even ones in one accumulator and the odd ones in another (both from 0), adds the two, then the remaining
// products in order; an element of the block's last nc' % 4 columns sums all kc' in order from 0; the element is
// then res + that sum, block after block (res is 0 first for an assignment).
#pragma once

#include <cstdint>

#include "nn/mlp.hpp"

namespace learner {

// res (outputs x batch, column-major) = W X: W row-major outputs x inputs (TrainableMlp's flat layout), X
// column-major inputs x batch, in Eigen's order for `Wt.transpose() * X` assigned with noalias(); `scratch` holds
// inputs x outputs doubles (W transposed). Valid when outputs, batch >= 2, inputs >= 1 and outputs + batch + inputs
// >= 20 (dense_product_applies); `level` chooses the SIMD kernel (unavailable levels run the scalar one).
void dense_forward_product(nn::SimdLevel level, const double* w, std::uint32_t outputs, std::uint32_t inputs,
                           const double* x, std::uint32_t batch, double* res, double* scratch);

// Whether dense_forward_product reproduces Eigen's product for these sizes (else Eigen's other paths apply).
inline bool dense_product_applies(std::uint32_t outputs, std::uint32_t inputs, std::uint32_t batch) {
  return outputs >= 2 && batch >= 2 && inputs >= 1 && outputs + batch + inputs >= 20;
}

}  // namespace learner
