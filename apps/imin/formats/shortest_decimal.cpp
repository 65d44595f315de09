#include "formats/shortest_decimal.hpp"

#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>

namespace imin_app {
namespace {

__extension__ using u128 = unsigned __int128;  // GCC and Clang: 128-bit products without a library

constexpr u128 power_of_ten(int k) {
  u128 p = 1;
  for (int i = 0; i < k; ++i) p *= 10;
  return p;
}

// 10^k for k in [0, 22]: the fast path scales by 10^1 to 10^22.
constexpr u128 kPowersOfTen[23] = {
    power_of_ten(0),  power_of_ten(1),  power_of_ten(2),  power_of_ten(3),  power_of_ten(4),  power_of_ten(5),
    power_of_ten(6),  power_of_ten(7),  power_of_ten(8),  power_of_ten(9),  power_of_ten(10), power_of_ten(11),
    power_of_ten(12), power_of_ten(13), power_of_ten(14), power_of_ten(15), power_of_ten(16), power_of_ten(17),
    power_of_ten(18), power_of_ten(19), power_of_ten(20), power_of_ten(21), power_of_ten(22)};

constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

constexpr std::uint64_t kPowers64[20] = {1u,
                                         10u,
                                         100u,
                                         1000u,
                                         10000u,
                                         100000u,
                                         1000000u,
                                         10000000u,
                                         100000000u,
                                         1000000000u,
                                         10000000000u,
                                         100000000000u,
                                         1000000000000u,
                                         10000000000000u,
                                         100000000000000u,
                                         1000000000000000u,
                                         10000000000000000u,
                                         100000000000000000u,
                                         1000000000000000000u,
                                         10000000000000000000u};

// The number of decimal digits of `value` (at least 1), from its bit length.
int digit_count(std::uint64_t value) {
  const int bits = 64 - std::countl_zero(value | 1);
  const int guess = (bits * 1233) >> 12;  // floor(bits * log10 2), the count or one less
  return guess + (value >= kPowers64[guess] ? 1 : 0);
}

// Writes exactly four digits of `value` (< 10^4) at `out`.
void write_four(std::uint32_t value, char* out) {
  std::memcpy(out, kDigitPairs + 2 * (value / 100), 2);
  std::memcpy(out + 2, kDigitPairs + 2 * (value % 100), 2);
}

// Writes exactly eight digits of `value` (< 10^8) at `out`; the two halves are independent.
void write_eight(std::uint32_t value, char* out) {
  write_four(value / 10000, out);
  write_four(value % 10000, out + 4);
}

// Writes the `n` digits of `value` at `out`: whole blocks of eight from the right, then the head.
void write_digits(std::uint64_t value, int n, char* out) {
  char* at = out + n;
  while (n > 8) {
    at -= 8;
    write_eight(static_cast<std::uint32_t>(value % 100000000u), at);
    value /= 100000000u;
    n -= 8;
  }
  while (value >= 100) {
    at -= 2;
    std::memcpy(at, kDigitPairs + 2 * (value % 100), 2);
    value /= 100;
  }
  if (value >= 10) {
    at -= 2;
    std::memcpy(at, kDigitPairs + 2 * value, 2);
  } else {
    *--at = static_cast<char>('0' + value);
  }
}

// Writes the digits `c` (no trailing zero) times 10^exponent in std::to_chars's notation: fixed or scientific,
// whichever is shorter, fixed on a tie.
char* write_notation(std::uint64_t c, int exponent, char* out) {
  const int n = digit_count(c);
  const int e = n - 1 + exponent;  // of the first digit
  const int magnitude = e < 0 ? -e : e;
  const int scientific = n + (n > 1 ? 1 : 0) + 2 + (magnitude >= 100 ? 3 : 2);
  const int fixed = e >= 0 ? (n > e + 1 ? n + 1 : e + 1) : n + 1 - e;
  char digits[20];
  write_digits(c, n, digits);
  if (fixed <= scientific) {
    if (e < 0) {
      *out++ = '0';
      *out++ = '.';
      for (int z = 0; z < -e - 1; ++z) *out++ = '0';
      std::memcpy(out, digits, static_cast<std::size_t>(n));
      return out + n;
    }
    if (n > e + 1) {
      std::memcpy(out, digits, static_cast<std::size_t>(e + 1));
      out += e + 1;
      *out++ = '.';
      std::memcpy(out, digits + e + 1, static_cast<std::size_t>(n - e - 1));
      return out + (n - e - 1);
    }
    std::memcpy(out, digits, static_cast<std::size_t>(n));
    out += n;
    for (int z = 0; z < e + 1 - n; ++z) *out++ = '0';
    return out;
  }
  *out++ = digits[0];
  if (n > 1) {
    *out++ = '.';
    std::memcpy(out, digits + 1, static_cast<std::size_t>(n - 1));
    out += n - 1;
  }
  *out++ = 'e';
  *out++ = e < 0 ? '-' : '+';
  if (magnitude >= 100) {
    *out++ = static_cast<char>('0' + magnitude / 100);
    std::memcpy(out, kDigitPairs + 2 * (magnitude % 100), 2);
  } else {
    std::memcpy(out, kDigitPairs + 2 * magnitude, 2);
  }
  return out + 2;
}

}  // namespace

char* write_shortest_decimal(double value, char* out) {
  const std::uint64_t bits = std::bit_cast<std::uint64_t>(value);
  const int biased = static_cast<int>((bits >> 52) & 0x7FF);
  const std::uint64_t fraction = bits & ((std::uint64_t{1} << 52) - 1);
  // value = m * 2^e with 2^52 <= m < 2^53; the fast path takes e in [-70, -1] (2^-18 <= |value| < 2^52) and a
  // significand that is not a power of two (whose rounding interval is lopsided).
  const int e = biased - 1075;
  if (e < -70 || e > -1 || fraction == 0) return std::to_chars(out, out + kShortestDecimalMaxChars, value).ptr;
  if (bits >> 63) *out++ = '-';
  const std::uint64_t m = fraction | (std::uint64_t{1} << 52);
  // Scale by 10^k so that the value lies in [10^16, 2 * 10^17): k = 16 - floor((e + 52) log10 2), in [1, 22].
  const int k = 16 - ((e + 52) * 78913 >> 18);
  const u128 scale = kPowersOfTen[k];
  // In units of 2^(e-1) / 10^k: the value is 2m, its rounding interval [2m - 1, 2m + 1] (ends included when m is
  // even: a tie reads back to the even significand).
  const int shift = 1 - e;
  const u128 mid = u128{2 * m} * scale;
  const u128 lo = mid - scale;
  const u128 hi = mid + scale;
  const u128 mask = (u128{1} << shift) - 1;
  const bool ends_included = (m & 1) == 0;
  // The integers (in units of 10^-k) inside the interval: [first, last].
  std::uint64_t first = static_cast<std::uint64_t>(lo >> shift);
  if ((lo & mask) != 0 || !ends_included) ++first;
  std::uint64_t last = static_cast<std::uint64_t>(hi >> shift);
  if ((hi & mask) == 0 && !ends_included) --last;
  // Remove digits while a multiple of ten units stays inside, as Ryu does; v follows floor(value / 10^t).
  std::uint64_t below = first - 1;
  std::uint64_t v = static_cast<std::uint64_t>(mid >> shift);
  const u128 rest = mid & mask;
  const u128 half = u128{1} << (shift - 1);
  int removed = -1;                // the last digit removed, -1 before any
  bool zeros_beneath = rest == 0;  // everything beneath that digit is zero
  int t = 0;
  while (last / 10 > below / 10) {
    if (removed >= 0) zeros_beneath = zeros_beneath && removed == 0;
    removed = static_cast<int>(v % 10);
    v /= 10;
    below /= 10;
    last /= 10;
    ++t;
  }
  // The nearest to the value (half to even), kept inside the interval.
  bool up;
  if (removed < 0) {
    up = rest > half || (rest == half && (v & 1) != 0);
  } else {
    up = removed > 5 || (removed == 5 && (!zeros_beneath || (v & 1) != 0));
  }
  std::uint64_t c = v + (up ? 1 : 0);
  if (c > last) c = v;
  if (c <= below) c = v + 1;
  return write_notation(c, t - k, out);
}

}  // namespace imin_app
