#!/usr/bin/env python3
"""Writes fixtures/special_functions/reference.csv: log-gamma, digamma and trigamma at double-precision arguments,
evaluated by mpmath at 50 significant digits and printed to 20. The arguments are exact binary64 values (repr), so
the reference is the true function at the very argument the C++ test passes in.

Usage: tools/gen-special-function-reference.py   (needs mpmath: apt-get install python3-mpmath)"""
import math
import os

import mpmath

mpmath.mp.dps = 50

# 400 log-spaced points over [1e-3, 1e6], plus the points where errors concentrate: the zeros of log-gamma (1, 2)
# and of digamma (1.4616...), the reduction boundaries (0.5, 1.5, 2.5, 10) and the values the issue names.
points = [10.0 ** (-3.0 + 9.0 * i / 399.0) for i in range(400)]
special = [0.5, 1.0, 1.5, 2.0, 2.5, 10.0, 171.5, 1e-3, 1e6, 1.4616321449683623, 1.4616321449683622,
           1.0 - 1e-8, 1.0 + 1e-8, 2.0 - 1e-8, 2.0 + 1e-8, 0.999, 1.001, 1.999, 2.001, 9.999999, 10.000001,
           2.4999999, 0.4999999, 1.4999999, 3.7, 5.25, 7.0, 100.0, 12345.678]
points = sorted(set(points + special))

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
path = os.path.join(root, "fixtures", "special_functions", "reference.csv")
temporary = path + ".tmp"
with open(temporary, "w") as out:
    out.write("# made by tools/gen-special-function-reference.py with mpmath %s at %d digits\n"
              % (mpmath.__version__, mpmath.mp.dps))
    out.write("x,log_gamma,digamma,trigamma\n")
    for x in points:
        value = mpmath.mpf(x)
        row = [repr(x)] + [mpmath.nstr(f(value), 20) for f in (mpmath.loggamma, mpmath.digamma,
                                                                 lambda v: mpmath.polygamma(1, v))]
        out.write(",".join(row) + "\n")
os.replace(temporary, path)
print("wrote", path, len(points), "rows")
