// The products of dense_products.hpp as one template over a lane type V of L doubles (GCC vector extensions;
// L = 1 is the scalar kernel), lanes across consecutive rows of the result within one column: every lane of a
// vector follows the same order (an element's order depends on its column and the depth only), so each lane is
// Eigen's element. Compiled once per instruction set (dense_product_*.cpp). Internal to learner/src/nets.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <cstring>

#include "learner/nets/dense_products.hpp"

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

template <class V>
inline V load_lanes(const double* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <class V>
inline void store_lanes(double* p, V v) {
  std::memcpy(p, &v, sizeof v);
}

// res(r0 .. r0 + R L, c), R vectors of L rows, for the columns [j2, j2 + ncb) of one column block and the depth
// block [k2, k2 + kcb). The columns of the 4-column panels go four at a time (4 R independent sums, each Eigen's
// even and odd accumulators), the rest one at a time; each broadcast of B serves all R vectors (R = 2 for
// AVX-512's 32 registers). Every lane performs Eigen's operations in Eigen's order whatever R is.
template <class V, int R>
inline void gemm_block(const GemmOperands& g, Eigen::Index r0, Eigen::Index k2, Eigen::Index kcb, Eigen::Index j2,
                       Eigen::Index ncb) {
  constexpr std::size_t L = sizeof(V) / sizeof(double);
  const Eigen::Index packet_cols4 = (ncb / 4) * 4, peeled_kc = kcb & ~Eigen::Index(7);
  const double* a = g.a + static_cast<std::size_t>(k2) * g.lda + r0;
  const std::size_t kb = g.ldb_k;
  const V zero = V{} * 0.0;
  Eigen::Index c = 0;
  for (; c < packet_cols4; c += 4) {
    const double* b0 = g.b + static_cast<std::size_t>(j2 + c) * g.ldb_c + static_cast<std::size_t>(k2) * kb;
    const double* bc[4] = {b0, b0 + g.ldb_c, b0 + 2 * g.ldb_c, b0 + 3 * g.ldb_c};
    V e[4 * R], o[4 * R];  // [j * R + r]: column j of the panel, row vector r
    for (int m = 0; m < 4 * R; ++m) e[m] = o[m] = zero;
    Eigen::Index k = 0;
    for (; k < peeled_kc; k += 2) {
      const double* ak = a + static_cast<std::size_t>(k) * g.lda;
      V ae[R], ao[R];
      for (int r = 0; r < R; ++r) {
        ae[r] = load_lanes<V>(ak + r * L);
        ao[r] = load_lanes<V>(ak + g.lda + r * L);
      }
      const std::size_t ke = k * kb, ko = (k + 1) * kb;
      for (int j = 0; j < 4; ++j) {
        const double be = bc[j][ke], bo = bc[j][ko];
        for (int r = 0; r < R; ++r) {
          e[j * R + r] = e[j * R + r] + ae[r] * be;
          o[j * R + r] = o[j * R + r] + ao[r] * bo;
        }
      }
    }
    for (int m = 0; m < 4 * R; ++m) e[m] = e[m] + o[m];
    for (; k < kcb; ++k) {
      const double* ak = a + static_cast<std::size_t>(k) * g.lda;
      const std::size_t kk = k * kb;
      for (int j = 0; j < 4; ++j) {
        const double bk = bc[j][kk];
        for (int r = 0; r < R; ++r) e[j * R + r] = e[j * R + r] + load_lanes<V>(ak + r * L) * bk;
      }
    }
    double* res = g.res + static_cast<std::size_t>(j2 + c) * g.rows + r0;
    for (int j = 0; j < 4; ++j) {
      for (int r = 0; r < R; ++r) {
        double* p = res + static_cast<std::size_t>(j) * g.rows + r * L;
        store_lanes<V>(p, load_lanes<V>(p) + e[j * R + r]);
      }
    }
  }
  for (; c < ncb; ++c) {
    const double* b = g.b + static_cast<std::size_t>(j2 + c) * g.ldb_c + static_cast<std::size_t>(k2) * kb;
    V acc[R];
    for (int r = 0; r < R; ++r) acc[r] = zero;
    for (Eigen::Index k = 0; k < kcb; ++k) {
      const double* ak = a + static_cast<std::size_t>(k) * g.lda;
      for (int r = 0; r < R; ++r) acc[r] = acc[r] + load_lanes<V>(ak + r * L) * b[k * kb];
    }
    double* res = g.res + static_cast<std::size_t>(j2 + c) * g.rows + r0;
    for (int r = 0; r < R; ++r) store_lanes<V>(res + r * L, load_lanes<V>(res + r * L) + acc[r]);
  }
}

template <class V, int L>
void gemm_lanes(const GemmOperands& g) {
  if (!g.accumulate) std::fill(g.res, g.res + static_cast<std::size_t>(g.rows) * g.cols, 0.0);
  const ProductBlocking b = product_blocking(g.rows, g.cols, g.depth);
  typedef double V1 __attribute__((vector_size(8)));
  typedef double V2 __attribute__((vector_size(16)));
  typedef double V4 __attribute__((vector_size(32)));
  for (Eigen::Index k2 = 0; k2 < g.depth; k2 += b.kc) {
    const Eigen::Index kcb = std::min<Eigen::Index>(k2 + b.kc, g.depth) - k2;
    for (Eigen::Index j2 = 0; j2 < g.cols; j2 += b.nc) {
      const Eigen::Index ncb = std::min<Eigen::Index>(j2 + b.nc, g.cols) - j2;
      Eigen::Index r0 = 0;
      if constexpr (L == 8) {
        for (; r0 + 2 * L <= g.rows; r0 += 2 * L) gemm_block<V, 2>(g, r0, k2, kcb, j2, ncb);
      }
      for (; r0 + L <= g.rows; r0 += L) gemm_block<V, 1>(g, r0, k2, kcb, j2, ncb);
      // The rows left over go in narrower vectors (the same order per lane), then one at a time.
      if constexpr (L > 4) {
        if (r0 + 4 <= g.rows) {
          gemm_block<V4, 1>(g, r0, k2, kcb, j2, ncb);
          r0 += 4;
        }
      }
      if constexpr (L > 2) {
        if (r0 + 2 <= g.rows) {
          gemm_block<V2, 1>(g, r0, k2, kcb, j2, ncb);
          r0 += 2;
        }
      }
      for (; r0 < g.rows; ++r0) gemm_block<V1, 1>(g, r0, k2, kcb, j2, ncb);
    }
  }
}

}  // namespace learner::detail
