#!/usr/bin/env python3
"""Prints the float32 constants of nn::tanh_f32 (the method: nn/src/tanh_lanes.hpp):
  P, with tanh(a) ~ a + a s P(s), s = a^2, on 0 <= a <= SMALL_LIMIT (degree SMALL_DEGREE - 1 in s);
  Q, with e^r ~ (r + 1) + r^2 Q(r), on |r| <= ln(2)/2 (degree EXP_DEGREE - 2 in r);
  ln 2 in two parts and 1 / ln 2.
Each polynomial is the interpolant at Chebyshev nodes (near-minimax), converted to the monomial basis in double and
rounded to float32. Pure Python, no dependencies.
Usage: tools/gen-tanh-coefficients.py; its values go into nn/include/nn/tanh_f32_constants.hpp."""
import math
import struct

SMALL_LIMIT = 0.75
SMALL_DEGREE = 6
EXP_DEGREE = 6


def f32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0]


def literal(x):
    """A float32 value as a C++ hexadecimal literal, without trailing zero digits."""
    mantissa, exponent = f32(x).hex().split("p")
    return mantissa.rstrip("0").rstrip(".") + "p" + exponent + "f"


def chebyshev_fit(g, lo, hi, degree):
    """Monomial coefficients (in t, lowest first) of the degree-`degree` interpolant of g at Chebyshev nodes."""
    n = degree + 1
    nodes = [math.cos(math.pi * (k + 0.5) / n) for k in range(n)]  # in [-1, 1]
    ts = [0.5 * (hi + lo) + 0.5 * (hi - lo) * u for u in nodes]
    values = [g(t) for t in ts]
    # Solve the Vandermonde system in t exactly enough with Gaussian elimination and partial pivoting.
    rows = [[t ** j for j in range(n)] + [v] for t, v in zip(ts, values)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(rows[r][c]))
        rows[c], rows[p] = rows[p], rows[c]
        for r in range(n):
            if r != c:
                m = rows[r][c] / rows[c][c]
                rows[r] = [a - m * b for a, b in zip(rows[r], rows[c])]
    return [rows[j][n] / rows[j][j] for j in range(n)]


def tanh_tail(s):  # (tanh(a) - a) / (a s), a = sqrt(s); its limit at 0 is -1/3
    if s < 1e-6:
        return -1.0 / 3.0 + 2.0 / 15.0 * s - 17.0 / 315.0 * s * s
    a = math.sqrt(s)
    return (math.tanh(a) - a) / (a * s)


def exp_tail(r):  # (e^r - 1 - r) / r^2; its limit at 0 is 1/2
    if abs(r) < 1e-4:
        return 0.5 + r / 6.0 + r * r / 24.0
    return math.expm1(r) / (r * r) - 1.0 / r


p = chebyshev_fit(tanh_tail, 0.0, SMALL_LIMIT ** 2, SMALL_DEGREE - 1)
q = chebyshev_fit(exp_tail, -math.log(2) / 2, math.log(2) / 2, EXP_DEGREE - 2)
print(f"// tools/gen-tanh-coefficients.py: small limit {SMALL_LIMIT}, P of degree {SMALL_DEGREE - 1} in s, Q of degree {EXP_DEGREE - 2}")
print("P = {" + ", ".join(literal(c) for c in p) + "}")
print("Q = {" + ", ".join(literal(c) for c in q) + "}")
ln2 = math.log(2)
hi = f32(ln2)
hi = struct.unpack("<f", struct.pack("<I", struct.unpack("<I", struct.pack("<f", hi))[0] & 0xFFFFF000))[0]
print("ln2_hi = " + literal(hi) + ", ln2_lo = " + literal(ln2 - hi) + ", log2e = " + literal(1 / ln2))
