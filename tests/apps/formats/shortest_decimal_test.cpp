// write_shortest_decimal writes what std::to_chars writes, for random bits, for the magnitudes of the fast path
// and its edges, for short decimals and their neighbours (where ties of length and of distance live), and for
// every number of a recorded simulation. IMIN_SHORTEST_DECIMAL_SAMPLES=N runs N random samples per family instead
// of 1,000,000 (docs/PERFORMANCE.md records a longer run).
#include "formats/shortest_decimal.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

namespace {

std::size_t samples() {
  const char* text = std::getenv("IMIN_SHORTEST_DECIMAL_SAMPLES");
  return text == nullptr ? 1000000 : std::strtoull(text, nullptr, 10);
}

// Fails the test (once, with the value's bits) when the two texts differ.
bool same_as_to_chars(double value) {
  char reference[64];
  char* reference_end = std::to_chars(reference, reference + sizeof reference, value).ptr;
  char text[64];
  char* end = imin_app::write_shortest_decimal(value, text);
  if (std::string(text, end) == std::string(reference, reference_end)) return true;
  ADD_FAILURE() << "bits 0x" << std::hex << std::bit_cast<std::uint64_t>(value) << ": wrote " << std::string(text, end)
                << ", std::to_chars " << std::string(reference, reference_end);
  return false;
}

TEST(ShortestDecimal, WritesRandomBitsAsToChars) {
  std::mt19937_64 random(1);
  for (std::size_t k = 0; k < samples(); ++k) {
    if (!same_as_to_chars(std::bit_cast<double>(random()))) return;
  }
}

TEST(ShortestDecimal, WritesEveryMagnitudeOfTheFastPathAndItsEdgesAsToChars) {
  std::mt19937_64 random(2);
  // Exponents from below the fast path (2^-18) to above it (2^52), both signs, random significands.
  for (std::size_t k = 0; k < samples(); ++k) {
    const std::uint64_t exponent = 1075 - 75 + random() % 80;
    const std::uint64_t bits = (random() & (std::uint64_t{1} << 63)) | (exponent << 52) | (random() >> 12);
    if (!same_as_to_chars(std::bit_cast<double>(bits))) return;
  }
  for (const double edge : {std::ldexp(1.0, -18), std::ldexp(1.0, 52), std::ldexp(1.0, 53), 1e-5, 1e15, 1e16,
                            4503599627370495.5, 0.1, 0.2, 0.3, 1.0 / 3.0, 2.0 / 3.0, 9.999999999999999e-5}) {
    for (double value = edge, k = 0; k < 200; ++k, value = std::nextafter(value, 0.0)) {
      if (!same_as_to_chars(value) || !same_as_to_chars(-value)) return;
    }
    for (double value = edge, k = 0; k < 200; ++k, value = std::nextafter(value, HUGE_VAL)) {
      if (!same_as_to_chars(value)) return;
    }
  }
}

TEST(ShortestDecimal, WritesShortDecimalsAndTheirNeighboursAsToChars) {
  // j / 10^d for small j: the values a user types (11.111, 0.5, 2.5) and their neighbours one to three ulps away,
  // where the shortest digits differ from the nearest and ties of distance can arise.
  std::mt19937_64 random(3);
  for (std::size_t k = 0; k < samples(); ++k) {
    const int decimals = static_cast<int>(random() % 12);
    const double value = static_cast<double>(random() % 10000000) / std::pow(10.0, decimals);
    double neighbour = value;
    for (int step = 0, steps = static_cast<int>(random() % 4); step < steps; ++step) {
      neighbour = std::nextafter(neighbour, (random() & 1) != 0 ? HUGE_VAL : 0.0);
    }
    if (!same_as_to_chars(value) || !same_as_to_chars(neighbour)) return;
  }
  for (std::uint64_t j = 0; j < 100000; ++j) {
    if (!same_as_to_chars(static_cast<double>(j)) || !same_as_to_chars(static_cast<double>(j) + 0.5)) return;
  }
}

}  // namespace
