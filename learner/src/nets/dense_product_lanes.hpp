// The forward product of dense_products.hpp as one template over a lane type V of L doubles (GCC vector
// extensions; L = 1 is the scalar kernel), lanes across consecutive outputs of one sample: every lane of a vector
// follows the same order (an element's order depends on its column, the sample), so each lane is Eigen's element.
// Compiled once per instruction set (dense_product_*.cpp). Internal to learner/src/nets.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <cstring>

namespace learner::detail {

// Eigen's blocking of a GEMM of res (rows x cols) = A (rows x depth) B.
struct ProductBlocking {
  Eigen::Index kc, mc, nc;
};
inline ProductBlocking product_blocking(Eigen::Index rows, Eigen::Index cols, Eigen::Index depth) {
  Eigen::Index kc = depth, mc = rows, nc = cols;
  Eigen::internal::computeProductBlockingSizes<double, double, 1, Eigen::Index>(kc, mc, nc, Eigen::Index(1));
  return {kc, mc, nc};
}

template <class V, int L>
inline V load_lanes(const double* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <class V, int L>
inline void store_lanes(double* p, V v) {
  std::memcpy(p, &v, sizeof v);
}

// res(o, s) for o in [o0, o0 + L), all s of one column block [j2, j2 + nc') and depth block [k2, k2 + kc').
template <class V, int L>
inline void forward_block(const double* wt, std::uint32_t outputs, const double* x, std::uint32_t inputs,
                          double* res, Eigen::Index o0, Eigen::Index k2, Eigen::Index kcb, Eigen::Index j2,
                          Eigen::Index ncb) {
  const Eigen::Index packet_cols4 = (ncb / 4) * 4, peeled_kc = kcb & ~Eigen::Index(7);
  for (Eigen::Index c = 0; c < ncb; ++c) {
    const double* xs = x + static_cast<std::size_t>(j2 + c) * inputs + k2;
    const double* w = wt + static_cast<std::size_t>(k2) * outputs + o0;
    V acc = V{} * 0.0;
    if (c < packet_cols4) {
      V odd = V{} * 0.0;
      Eigen::Index k = 0;
      for (; k < peeled_kc; k += 2) {
        acc = acc + load_lanes<V, L>(w + static_cast<std::size_t>(k) * outputs) * xs[k];
        odd = odd + load_lanes<V, L>(w + static_cast<std::size_t>(k + 1) * outputs) * xs[k + 1];
      }
      acc = acc + odd;
      for (; k < kcb; ++k) acc = acc + load_lanes<V, L>(w + static_cast<std::size_t>(k) * outputs) * xs[k];
    } else {
      for (Eigen::Index k = 0; k < kcb; ++k) acc = acc + load_lanes<V, L>(w + static_cast<std::size_t>(k) * outputs) * xs[k];
    }
    double* r = res + static_cast<std::size_t>(j2 + c) * outputs + o0;
    store_lanes<V, L>(r, load_lanes<V, L>(r) + acc);
  }
}

template <class V, int L>
void dense_forward_lanes(const double* w, std::uint32_t outputs, std::uint32_t inputs, const double* x,
                         std::uint32_t batch, double* res, double* scratch) {
  // W transposed (inputs x outputs), so that L consecutive outputs of one input are contiguous.
  for (std::uint32_t o = 0; o < outputs; ++o)
    for (std::uint32_t i = 0; i < inputs; ++i) scratch[static_cast<std::size_t>(i) * outputs + o] = w[o * inputs + i];
  std::fill(res, res + static_cast<std::size_t>(outputs) * batch, 0.0);
  const ProductBlocking b = product_blocking(outputs, batch, inputs);
  for (Eigen::Index k2 = 0; k2 < inputs; k2 += b.kc) {
    const Eigen::Index kcb = std::min<Eigen::Index>(k2 + b.kc, inputs) - k2;
    for (Eigen::Index j2 = 0; j2 < batch; j2 += b.nc) {
      const Eigen::Index ncb = std::min<Eigen::Index>(j2 + b.nc, batch) - j2;
      Eigen::Index o0 = 0;
      for (; o0 + L <= outputs; o0 += L) forward_block<V, L>(scratch, outputs, x, inputs, res, o0, k2, kcb, j2, ncb);
      typedef double V1 __attribute__((vector_size(8)));
      for (; o0 < outputs; ++o0) forward_block<V1, 1>(scratch, outputs, x, inputs, res, o0, k2, kcb, j2, ncb);
    }
  }
}

}  // namespace learner::detail
