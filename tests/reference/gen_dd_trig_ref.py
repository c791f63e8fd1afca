#!/usr/bin/env python3
"""gen_dd_trig_ref.py - reference for src/ddouble.h's double-double sine and
1 - cosine (ws_dd_sin_omc, ws_dd_sin_omc_tab): sin x and 1 - cos x = 2
sin^2(x/2) at 60 digits (mpmath), each as three doubles hi + mid + lo (about
160 bits), at doubles x spread over [-pi/2, pi/2]: the ends of the table's
intervals j/64 and one ulp either side, tiny x, uniform and log-uniform x
(fixed seed).  Writes tests/reference/dd_trig_ref.h.

    python3 tests/reference/gen_dd_trig_ref.py > tests/reference/dd_trig_ref.h
"""
import math
import random

import mpmath as mp

mp.mp.dps = 60


def triple(v):
    hi = float(v)
    r = v - mp.mpf(hi)
    mid = float(r)
    lo = float(r - mp.mpf(mid))
    return hi, mid, lo


def main():
    rng = random.Random(20261224)
    xs = [math.pi / 2, -math.pi / 2, 1e-130, 1e-20, 1e-8, 0.3, -0.3]
    for j in range(1, 101):
        a = j / 64.0
        xs += [a, math.nextafter(a, 0.0), math.nextafter(a, 2.0)]
    xs += [rng.uniform(0.0, math.pi / 2) for _ in range(100)]
    xs += [math.exp(-rng.uniform(0.0, 40.0)) for _ in range(60)]
    xs += [-rng.uniform(0.0, math.pi / 2) for _ in range(20)]
    xs = [x for x in xs if abs(x) <= math.pi / 2]
    print("/* dd_trig_ref.h - written by tests/reference/gen_dd_trig_ref.py (mpmath %s, 60 digits):"
          % mp.__version__)
    print(" * x, sin x as hi + mid + lo, 1 - cos x as hi + mid + lo. */")
    print("static const double dd_trig_ref[][7] = {")
    for x in xs:
        xm = mp.mpf(x)
        s = triple(mp.sin(xm))
        u = triple(2 * mp.sin(xm / 2) ** 2)
        print("    { %r, %r, %r, %r, %r, %r, %r }," % ((x,) + s + u))
    print("};")


if __name__ == "__main__":
    main()
