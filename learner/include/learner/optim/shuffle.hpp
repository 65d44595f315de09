// The minibatch order every learner loop uses: a Fisher-Yates shuffle driven by a counter-based stream, so the
// order is a function of the stream's position only (and a checkpoint that stores the position restores it).
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "kernel/random/random_stream.hpp"

namespace learner {

// Permutes `order` in place, from its last element down, each swap partner drawn as next_u64() % (k + 1).
inline void shuffle_in_place(std::vector<std::size_t>& order, kernel::random::RandomStream& stream) {
  for (std::size_t k = order.size(); k > 1; --k) {
    const std::size_t j = static_cast<std::size_t>(stream.next_u64() % k);
    std::swap(order[k - 1], order[j]);
  }
}

// 0, 1, ..., n - 1.
inline std::vector<std::size_t> identity_order(std::size_t n) {
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = k;
  return order;
}

}  // namespace learner
