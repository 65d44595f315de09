// The shortest decimal text that reads back to a double, exactly as std::to_chars(first, last, value) writes it
// (the shortest round-trip digits, nearest the value on a tie of lengths, in fixed or scientific notation,
// whichever is shorter, fixed on a tie), but about twice as fast for the numbers a simulation writes: magnitudes
// from 2^-18 (3.8e-6) to 2^52 (4.5e15) take an exact 128-bit integer path (the value and its rounding interval
// scaled by a power of ten; the digits from the interval, as in Ryu); every other value (zero, subnormals, huge
// or tiny magnitudes, a significand that is a power of two, infinities, NaN) goes to std::to_chars.
#pragma once

namespace imin_app {

// The longest text write_shortest_decimal writes: "-2.2250738585072014e-308".
inline constexpr int kShortestDecimalMaxChars = 24;

// Writes `value` at `out` (kShortestDecimalMaxChars of room) as std::to_chars would; returns the end of the text.
char* write_shortest_decimal(double value, char* out);

}  // namespace imin_app
