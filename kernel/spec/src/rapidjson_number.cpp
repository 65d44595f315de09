// The conversion rapidjson's Reader::ParseNumber performs without kParseFullPrecisionFlag, written from its
// documented behaviour: the significand's digits are gathered in a 32-bit, then a 64-bit integer, the fraction's
// while the integer stays below 2^53, then in a double (d = 10 d + digit) for up to 17 significant digits; the
// remaining digits are dropped; the result is that significand times (or divided by) 10^p, p the decimal exponent,
// with 10^p a correctly rounded double (and in two steps below 10^-308).
#include "rapidjson_number.hpp"

#include <charconv>
#include <cstdint>
#include <limits>
#include <string>

namespace kernel::spec {
namespace {

// 10^n for 0 <= n <= 308, correctly rounded (as a literal 1e<n> is).
double power_of_ten(int n) {
  const std::string literal = "1e" + std::to_string(n);
  double value = 0.0;
  std::from_chars(literal.data(), literal.data() + literal.size(), value);
  return value;
}

// significand x 10^exponent as rapidjson's fast path scales it.
double scaled(double significand, int exponent) {
  if (exponent < -308) return 0.0;
  if (exponent >= 0) return significand * power_of_ten(exponent);
  return significand / power_of_ten(-exponent);
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

double rapidjson_default_double(std::string_view text) {
  std::size_t k = 0;
  const auto peek = [&]() { return k < text.size() ? text[k] : '\0'; };
  const auto take = [&]() { return static_cast<unsigned>(text[k++] - '0'); };
  const bool minus = peek() == '-';
  if (minus) ++k;

  std::uint32_t small = 0;  // the integer part while it fits 32 bits
  std::uint64_t wide = 0;   // then 64 bits
  bool use_wide = false;
  double d = 0.0;  // then a double
  bool use_double = false;
  int significant_digits = 0;  // digits after the first one counted, as rapidjson counts them
  if (peek() == '0') {
    ++k;
  } else if (is_digit(peek())) {
    small = take();
    const std::uint32_t limit = minus ? 214748364u : 429496729u;  // (2^31 or 2^32 - 1) / 10
    const char last = minus ? '8' : '5';
    while (is_digit(peek())) {
      if (small >= limit && (small != limit || peek() > last)) {
        wide = small;
        use_wide = true;
        break;
      }
      small = small * 10 + take();
      ++significant_digits;
    }
  }
  if (use_wide) {
    const std::uint64_t limit = minus ? 0x0CCCCCCCCCCCCCCCull : 0x1999999999999999ull;  // (2^63 or 2^64 - 1) / 10
    const char last = minus ? '8' : '5';
    while (is_digit(peek())) {
      if (wide >= limit && (wide != limit || peek() > last)) {
        d = static_cast<double>(wide);
        use_double = true;
        break;
      }
      wide = wide * 10 + take();
      ++significant_digits;
    }
  }
  if (use_double) {
    while (is_digit(peek())) d = d * 10 + static_cast<double>(take());
  }

  int fraction_exponent = 0;
  if (peek() == '.') {
    ++k;
    if (!use_double) {
      if (!use_wide) wide = small;
      while (is_digit(peek()) && wide <= 0x1FFFFFFFFFFFFFull) {  // 2^53 - 1
        wide = wide * 10 + take();
        --fraction_exponent;
        if (wide != 0) ++significant_digits;
      }
      d = static_cast<double>(wide);
      use_double = true;
    }
    while (is_digit(peek())) {
      if (significant_digits < 17) {
        d = d * 10.0 + static_cast<double>(take());
        --fraction_exponent;
        if (d > 0.0) ++significant_digits;
      } else {
        ++k;
      }
    }
  }

  int exponent = 0;
  if (peek() == 'e' || peek() == 'E') {
    ++k;
    if (!use_double) {
      d = static_cast<double>(use_wide ? wide : small);
      use_double = true;
    }
    bool exponent_minus = false;
    if (peek() == '+') {
      ++k;
    } else if (peek() == '-') {
      exponent_minus = true;
      ++k;
    }
    const int largest = exponent_minus ? (fraction_exponent + 2147483639) / 10 : 308 - fraction_exponent;
    while (is_digit(peek())) {
      exponent = exponent * 10 + static_cast<int>(take());
      if (exponent > largest) {
        if (!exponent_minus)
          return minus ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
        while (is_digit(peek())) ++k;
      }
    }
    if (exponent_minus) exponent = -exponent;
  }
  if (!use_double) {  // an integer: exact below 2^53
    const double integer = use_wide ? static_cast<double>(wide) : static_cast<double>(small);
    return minus ? -integer : integer;
  }
  const int p = exponent + fraction_exponent;
  d = p < -308 ? scaled(scaled(d, -308), p + 308) : scaled(d, p);
  return minus ? -d : d;
}

}  // namespace kernel::spec
