// Mt19937: the 32-bit Mersenne Twister of Matsumoto and Nishimura (1998), exactly as the C++ standard specifies
// std::mt19937 (the 10,000th output from the default seed 5489 is 4123659995). imin uses it for one purpose only:
// to draw CityFlow's random choices (vehicle priorities, first lanes) from the same stream CityFlow draws them, so
// that a CityFlow scenario runs as CityFlow runs it. Everything else uses the counter-based RandomStream.
#pragma once

#include <array>
#include <cstdint>

namespace kernel::random {

// The standard's mt19937 engine.
class Mt19937 {
 public:
  // Seeds the state as std::mt19937(seed) does.
  explicit constexpr Mt19937(std::uint32_t seed = 5489u) {
    state_[0] = seed;
    for (std::uint32_t i = 1; i < kN; ++i) {
      state_[i] = 1812433253u * (state_[i - 1] ^ (state_[i - 1] >> 30)) + i;
    }
    index_ = kN;
  }

  // The next 32-bit output.
  constexpr std::uint32_t operator()() {
    if (index_ >= kN) twist();
    std::uint32_t y = state_[index_++];
    y ^= y >> 11;
    y ^= (y << 7) & 0x9d2c5680u;
    y ^= (y << 15) & 0xefc60000u;
    y ^= y >> 18;
    return y;
  }

 private:
  static constexpr std::uint32_t kN = 624;
  static constexpr std::uint32_t kM = 397;

  constexpr void twist() {
    for (std::uint32_t i = 0; i < kN; ++i) {
      const std::uint32_t y = (state_[i] & 0x80000000u) | (state_[(i + 1) % kN] & 0x7fffffffu);
      state_[i] = state_[(i + kM) % kN] ^ (y >> 1) ^ ((y & 1u) != 0 ? 0x9908b0dfu : 0u);
    }
    index_ = 0;
  }

  std::array<std::uint32_t, kN> state_{};
  std::uint32_t index_ = kN;
};

}  // namespace kernel::random
