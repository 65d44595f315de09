// The cosine of a fraction of a turn, from +, -, * and / only, the same bits on every machine: Box-Muller's
// cos(2 pi u) without libm. Measuring the angle in turns makes the range reduction exact (4u and its integer part
// are exact in binary for t >= 0), so no multiple of pi is ever subtracted. Accuracy (tests/elementary/
// trigonometric_test.cpp, against long double): within 2e-16 absolute for t >= 0; for t < 0 the fraction
// t - floor(t) rounds, which adds up to 2 pi 2^-53 (within 8e-16).
#pragma once

namespace elementary {

// cos(2 pi t) for a finite t in turns (t = 0.25 is a quarter turn, cos = 0 exactly); NaN for NaN or an infinity.
double cos_turns(double t);

}  // namespace elementary
