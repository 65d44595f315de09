#!/usr/bin/python3
"""Prints the float32 constants of nn::tanh_f32 and nn::exp_f32 (the methods: nn/src/tanh_lanes.hpp and
nn/src/exp_log_f32.cpp):
  tanh: P and Q, with tanh(x) ~ x P(s) / Q(s), s = x^2, on 0 <= x <= TANH_CLAMP, P(0) = Q(0) = 1, P of degree
        TANH_P_DEGREE and Q of degree TANH_Q_DEGREE in s: a rational fit of least maximum relative error (Loeb's
        linearisation with Lawson's reweighting, in double precision on 12,000 points) rounded to float32;
  exp:  Q, with e^r ~ (r + 1) + r^2 Q(r), on |r| <= ln(2)/2 (degree EXP_DEGREE - 2 in r), the interpolant at
        Chebyshev nodes; ln 2 in two parts and 1 / ln 2.
Uses numpy (Debian's python3-numpy). Usage: tools/gen-tanh-coefficients.py; its values go into
nn/include/nn/tanh_f32_constants.hpp (and the C header's kernel, nn/c_export/imin_policy_f32.c)."""
import math
import struct

import numpy as np

TANH_CLAMP = 9.02  # float32's tanh is 1 from 9.011 on
TANH_P_DEGREE = 5
TANH_Q_DEGREE = 3
EXP_DEGREE = 6


def f32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0]


def literal(x):
    """A float32 value as a C++ hexadecimal literal, without trailing zero digits."""
    mantissa, exponent = f32(x).hex().split("p")
    return mantissa.rstrip("0").rstrip(".") + "p" + exponent + "f"


def tanh_rational(clamp, p_degree, q_degree):
    """Coefficients (lowest first, in s = x^2) of P and Q with P(0) = Q(0) = 1 and x P(s) / Q(s) ~ tanh(x) on
    [0, clamp], of least maximum relative error; and that error (before rounding to float32)."""
    x = np.unique(np.concatenate([np.linspace(0.0, clamp, 6000),
                                  0.5 * clamp * (1.0 - np.cos(np.linspace(0.0, math.pi, 6000)))]))
    g = np.array([math.tanh(v) / v if v > 0.0 else 1.0 for v in x])  # tanh(x) / x
    scale = clamp * clamp
    t = x * x / scale  # in [0, 1], so the fit is well conditioned; converted to s at the end
    vp = np.vander(t, p_degree + 1, increasing=True)
    vq = np.vander(t, q_degree + 1, increasing=True)
    weight = np.full_like(t, 1.0 / t.size)
    q_previous = np.ones_like(t)
    best = None
    for _ in range(400):
        # P(t) - g Q(t) = 0 relative to g Q_previous(t), with the constant terms fixed at 1.
        rows = np.hstack([vp[:, 1:], -g[:, None] * vq[:, 1:]]) / (g * q_previous)[:, None]
        rhs = (g - 1.0) / (g * q_previous)
        root = np.sqrt(weight)
        c, *_ = np.linalg.lstsq(rows * root[:, None], rhs * root, rcond=None)
        p = np.concatenate([[1.0], c[:p_degree]])
        q = np.concatenate([[1.0], c[p_degree:]])
        pq = (vp @ p) / (vq @ q)
        error = (pq - g) / g
        worst = float(np.max(np.abs(error)))
        if best is None or worst < best[0]:
            best = (worst, p, q)
        q_previous = vq @ q
        weight = np.maximum(weight * np.abs(error), 1e-300)
        weight /= weight.sum()
    worst, p, q = best
    return p / scale ** np.arange(p_degree + 1), q / scale ** np.arange(q_degree + 1), worst


def chebyshev_fit(g, lo, hi, degree):
    """Monomial coefficients (in t, lowest first) of the degree-`degree` interpolant of g at Chebyshev nodes."""
    n = degree + 1
    nodes = [math.cos(math.pi * (k + 0.5) / n) for k in range(n)]  # in [-1, 1]
    ts = [0.5 * (hi + lo) + 0.5 * (hi - lo) * u for u in nodes]
    return list(np.linalg.solve(np.vander(ts, n, increasing=True), [g(t) for t in ts]))


def exp_tail(r):  # (e^r - 1 - r) / r^2; its limit at 0 is 1/2
    if abs(r) < 1e-4:
        return 0.5 + r / 6.0 + r * r / 24.0
    return math.expm1(r) / (r * r) - 1.0 / r


p, q, worst = tanh_rational(TANH_CLAMP, TANH_P_DEGREE, TANH_Q_DEGREE)
print(f"// tools/gen-tanh-coefficients.py: tanh clamp {TANH_CLAMP}, P of degree {TANH_P_DEGREE} and Q of degree "
      f"{TANH_Q_DEGREE} in s (fit's relative error {worst:.3e} before rounding); exp's Q of degree {EXP_DEGREE - 2}")
print("tanh P = {" + ", ".join(literal(c) for c in p) + "}")
print("tanh Q = {" + ", ".join(literal(c) for c in q) + "}")
print("tanh clamp = " + literal(TANH_CLAMP))
eq = chebyshev_fit(exp_tail, -math.log(2) / 2, math.log(2) / 2, EXP_DEGREE - 2)
print("exp Q = {" + ", ".join(literal(c) for c in eq) + "}")
ln2 = math.log(2)
hi = f32(ln2)
hi = struct.unpack("<f", struct.pack("<I", struct.unpack("<I", struct.pack("<f", hi))[0] & 0xFFFFF000))[0]
print("ln2_hi = " + literal(hi) + ", ln2_lo = " + literal(ln2 - hi) + ", log2e = " + literal(1 / ln2))
