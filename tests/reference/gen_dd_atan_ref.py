#!/usr/bin/env python3
"""gen_dd_atan_ref.py - reference for src/ddouble.h's double-double
x - atan x (ws_dd_x_minus_atan): with mpmath at 250 digits (x - atan x
cancels about 3 log10(1/x) digits below x = 1: 120 at 1e-40), checked
against 300 digits (agreement to 1e-150 relative asserted), as three doubles
hi + mid + lo (about 160 bits), at double-double x = hi + lo spread over
(0, 1e6]: tiny x (the series' shortest sums), x next to the series' limit
1/8 and to the numbers of terms' switches, log-uniform x up to 1e6 (the
halvings), some with a nonzero lo (fixed seed), and the negatives of some.
Writes tests/reference/dd_atan_ref.h.

    python3 tests/reference/gen_dd_atan_ref.py > tests/reference/dd_atan_ref.h
"""
import math
import os
import random
import sys

import mpmath as mp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gen_dd_trig_ref import triple  # noqa: E402  (a value as hi + mid + lo)

mp.mp.dps = 250


def main():
    rng = random.Random(20261224)
    xs = [(1e-40, 0.0), (1e-8, 0.0), (0.125, 0.0), (math.nextafter(0.125, 0.0), 0.0),
          (math.nextafter(0.125, 1.0), 0.0), (1.0, 0.0), (1e6, 0.0)]
    for x in [2.0 ** -e for e in range(3, 60)]:  # around the switches of the number of terms
        xs += [(x, 0.0), (math.nextafter(x, 0.0), 0.0), (x * 1.3, 0.0)]
    for _ in range(150):
        xs.append((math.exp(rng.uniform(math.log(1e-12), math.log(1e6))), 0.0))
    for _ in range(60):
        hi = math.exp(rng.uniform(math.log(1e-9), math.log(10.0)))
        lo = rng.uniform(-0.5, 0.5) * math.ulp(hi)
        xs.append((hi, lo))
    xs += [(-hi, -lo) for hi, lo in xs[::7]]
    print("/* dd_atan_ref.h - written by tests/reference/gen_dd_atan_ref.py (mpmath %s, 250 digits):"
          % mp.__version__)
    print(" * x as hi, lo; x - atan x as hi + mid + lo. */")
    print("static const double dd_atan_ref[][5] = {")
    for hi, lo in xs:
        x = mp.mpf(hi) + mp.mpf(lo)
        v = x - mp.atan(x)
        with mp.workdps(300):
            w = x - mp.atan(x)
        assert abs(v - w) <= mp.mpf(10) ** -150 * abs(w)
        r = triple(v)
        print("    { %r, %r, %r, %r, %r }," % ((hi, lo) + r))
    print("};")


main()
