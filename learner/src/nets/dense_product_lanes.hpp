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

// res(r0 .. r0 + L, c) for the columns [j2, j2 + ncb) of one column block and the depth block [k2, k2 + kcb). The
// columns of the 4-column panels go four at a time (eight independent sums: Eigen's even and odd accumulators of
// each), the rest one at a time.
template <class V>
inline void gemm_block(const GemmOperands& g, Eigen::Index r0, Eigen::Index k2, Eigen::Index kcb, Eigen::Index j2,
                       Eigen::Index ncb) {
  const Eigen::Index packet_cols4 = (ncb / 4) * 4, peeled_kc = kcb & ~Eigen::Index(7);
  const double* a = g.a + static_cast<std::size_t>(k2) * g.lda + r0;
  const std::size_t kb = g.ldb_k;
  Eigen::Index c = 0;
  for (; c < packet_cols4; c += 4) {
    const double* b0 = g.b + static_cast<std::size_t>(j2 + c) * g.ldb_c + static_cast<std::size_t>(k2) * kb;
    const double* b1 = b0 + g.ldb_c;
    const double* b2 = b1 + g.ldb_c;
    const double* b3 = b2 + g.ldb_c;
    const V zero = V{} * 0.0;
    V e0 = zero, e1 = zero, e2 = zero, e3 = zero, o0 = zero, o1 = zero, o2 = zero, o3 = zero;
    Eigen::Index k = 0;
    for (; k < peeled_kc; k += 2) {
      const V ae = load_lanes<V>(a + static_cast<std::size_t>(k) * g.lda);
      const V ao = load_lanes<V>(a + static_cast<std::size_t>(k + 1) * g.lda);
      const std::size_t ke = k * kb, ko = (k + 1) * kb;
      e0 = e0 + ae * b0[ke];
      e1 = e1 + ae * b1[ke];
      e2 = e2 + ae * b2[ke];
      e3 = e3 + ae * b3[ke];
      o0 = o0 + ao * b0[ko];
      o1 = o1 + ao * b1[ko];
      o2 = o2 + ao * b2[ko];
      o3 = o3 + ao * b3[ko];
    }
    e0 = e0 + o0;
    e1 = e1 + o1;
    e2 = e2 + o2;
    e3 = e3 + o3;
    for (; k < kcb; ++k) {
      const V ak = load_lanes<V>(a + static_cast<std::size_t>(k) * g.lda);
      const std::size_t kk = k * kb;
      e0 = e0 + ak * b0[kk];
      e1 = e1 + ak * b1[kk];
      e2 = e2 + ak * b2[kk];
      e3 = e3 + ak * b3[kk];
    }
    double* r = g.res + static_cast<std::size_t>(j2 + c) * g.rows + r0;
    store_lanes<V>(r, load_lanes<V>(r) + e0);
    store_lanes<V>(r + g.rows, load_lanes<V>(r + g.rows) + e1);
    store_lanes<V>(r + 2 * g.rows, load_lanes<V>(r + 2 * g.rows) + e2);
    store_lanes<V>(r + 3 * g.rows, load_lanes<V>(r + 3 * g.rows) + e3);
  }
  for (; c < ncb; ++c) {
    const double* b = g.b + static_cast<std::size_t>(j2 + c) * g.ldb_c + static_cast<std::size_t>(k2) * kb;
    V acc = V{} * 0.0;
    for (Eigen::Index k = 0; k < kcb; ++k)
      acc = acc + load_lanes<V>(a + static_cast<std::size_t>(k) * g.lda) * b[k * kb];
    double* r = g.res + static_cast<std::size_t>(j2 + c) * g.rows + r0;
    store_lanes<V>(r, load_lanes<V>(r) + acc);
  }
}

// gemm_block for two vectors of rows at once (r0 and r0 + lanes): each broadcast of B serves both, sixteen
// independent sums (for AVX-512's 32 registers).
template <class V, int L>
inline void gemm_block_pair(const GemmOperands& g, Eigen::Index r0, Eigen::Index k2, Eigen::Index kcb, Eigen::Index j2,
                            Eigen::Index ncb) {
  const Eigen::Index packet_cols4 = (ncb / 4) * 4, peeled_kc = kcb & ~Eigen::Index(7);
  const double* a = g.a + static_cast<std::size_t>(k2) * g.lda + r0;
  const std::size_t kb = g.ldb_k;
  Eigen::Index c = 0;
  for (; c < packet_cols4; c += 4) {
    const double* b0 = g.b + static_cast<std::size_t>(j2 + c) * g.ldb_c + static_cast<std::size_t>(k2) * kb;
    const double* b1 = b0 + g.ldb_c;
    const double* b2 = b1 + g.ldb_c;
    const double* b3 = b2 + g.ldb_c;
    const V zero = V{} * 0.0;
    V e[8] = {zero, zero, zero, zero, zero, zero, zero, zero}, o[8] = {zero, zero, zero, zero, zero, zero, zero, zero};
    Eigen::Index k = 0;
    for (; k < peeled_kc; k += 2) {
      const double* ak = a + static_cast<std::size_t>(k) * g.lda;
      const V ae0 = load_lanes<V>(ak), ae1 = load_lanes<V>(ak + L);
      const V ao0 = load_lanes<V>(ak + g.lda), ao1 = load_lanes<V>(ak + g.lda + L);
      const std::size_t ke = k * kb, ko = (k + 1) * kb;
      const double be[4] = {b0[ke], b1[ke], b2[ke], b3[ke]}, bo[4] = {b0[ko], b1[ko], b2[ko], b3[ko]};
      for (int j = 0; j < 4; ++j) {
        e[j] = e[j] + ae0 * be[j];
        e[4 + j] = e[4 + j] + ae1 * be[j];
        o[j] = o[j] + ao0 * bo[j];
        o[4 + j] = o[4 + j] + ao1 * bo[j];
      }
    }
    for (int j = 0; j < 8; ++j) e[j] = e[j] + o[j];
    for (; k < kcb; ++k) {
      const double* ak = a + static_cast<std::size_t>(k) * g.lda;
      const V a0 = load_lanes<V>(ak), a1 = load_lanes<V>(ak + L);
      const std::size_t kk = k * kb;
      const double bk[4] = {b0[kk], b1[kk], b2[kk], b3[kk]};
      for (int j = 0; j < 4; ++j) {
        e[j] = e[j] + a0 * bk[j];
        e[4 + j] = e[4 + j] + a1 * bk[j];
      }
    }
    double* r = g.res + static_cast<std::size_t>(j2 + c) * g.rows + r0;
    for (int j = 0; j < 4; ++j) {
      double* rj = r + static_cast<std::size_t>(j) * g.rows;
      store_lanes<V>(rj, load_lanes<V>(rj) + e[j]);
      store_lanes<V>(rj + L, load_lanes<V>(rj + L) + e[4 + j]);
    }
  }
  for (; c < ncb; ++c) {
    const double* b = g.b + static_cast<std::size_t>(j2 + c) * g.ldb_c + static_cast<std::size_t>(k2) * kb;
    V acc0 = V{} * 0.0, acc1 = V{} * 0.0;
    for (Eigen::Index k = 0; k < kcb; ++k) {
      const double* ak = a + static_cast<std::size_t>(k) * g.lda;
      acc0 = acc0 + load_lanes<V>(ak) * b[k * kb];
      acc1 = acc1 + load_lanes<V>(ak + L) * b[k * kb];
    }
    double* r = g.res + static_cast<std::size_t>(j2 + c) * g.rows + r0;
    store_lanes<V>(r, load_lanes<V>(r) + acc0);
    store_lanes<V>(r + L, load_lanes<V>(r + L) + acc1);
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
        for (; r0 + 2 * L <= g.rows; r0 += 2 * L) gemm_block_pair<V, L>(g, r0, k2, kcb, j2, ncb);
      }
      for (; r0 + L <= g.rows; r0 += L) gemm_block<V>(g, r0, k2, kcb, j2, ncb);
      // The rows left over go in narrower vectors (the same order per lane), then one at a time.
      if constexpr (L > 4) {
        if (r0 + 4 <= g.rows) {
          gemm_block<V4>(g, r0, k2, kcb, j2, ncb);
          r0 += 4;
        }
      }
      if constexpr (L > 2) {
        if (r0 + 2 <= g.rows) {
          gemm_block<V2>(g, r0, k2, kcb, j2, ncb);
          r0 += 2;
        }
      }
      for (; r0 < g.rows; ++r0) gemm_block<V1>(g, r0, k2, kcb, j2, ncb);
    }
  }
}

}  // namespace learner::detail
