#!/usr/bin/env python3
"""gen_orbit_F_ref.py - 1 - cos theta at points of orbits that run close to
the tangency limit or to the saddle, where the closed form's bracket cancels
and the library sums 1 - cos theta as an integral of positive terms in P
(src/period_orbit.c: ws_orbit_F_tangency, ws_orbit_F_turning).  Writes
tests/reference/orbit_F_ref.h.

    python3 tests/reference/gen_orbit_F_ref.py [--out FILE]

Method: the ERRATA's first integral, none of the library's code: on the
orbit through (A, 0), I(psi, theta) = I(A, 0) with
  I = cos(theta)/W - (l + k h^2/B)(1/(cos psi W) - 1)
      + (l/h)(atan(1/h) - atan(cos psi W/h)),
solved for cos theta and evaluated naively at 100 digits and at 160; the
two must agree to 1e-40 relative (the terms cancel by at most ~1e25 here).
The points: psi = A - 2x with x a multiple of ulp(A)/2, so that psi is an
exact double and the library's (psi, x) is the point itself.
The models (exact doubles, V = 1):
  - the saddle on the tangency limit: c0 = h/sqrt(1 + h^2),
    k = (c0 - l)/c0^2 + d/c0^2 (so n(c0) = d), h from 0.3 to 1000,
    l in {0, 3e-16, 1e-12, 1e-9}, d in {1e-14, 1e-9, 1e-5, -1e-13};
    A = atan(1/h) (1 - 10^-j), j = 2, 5, 8, 12, where the orbit is closed;
  - the saddle at small h: k in {1.2, 1.75, 1.98}, h from 1e-8 to 0.1,
    l in {0, 3e-16, 1e-12}; A = psi_saddle (1 - 10^-j), j = 3, 8, 13.
Points where theta is not in (0, pi/2) or D <= 0 (ws_orbit_point's
EDOMAIN) are left out.
"""
import argparse
import math
import sys

import mpmath
from mpmath import mp, mpf


def ulp(x):
    return math.ulp(x)


def orbit_F_at(h, k, l, A, psi):
    """1 - cos theta at psi on the orbit through (A, 0), at the current
    precision (A, psi mpf)."""
    h, k, l = mpf(h), mpf(k), mpf(l)
    B = 1 + h * h
    c1 = l + k * h * h / B
    ath = mpmath.atan(1 / h)

    def parts(p):
        cp = mpmath.cos(p)
        W = mpmath.sqrt(1 - (h * mpmath.tan(p)) ** 2)
        return W, - c1 * (1 / (cp * W) - 1) + (l / h) * (ath - mpmath.atan(cp * W / h))

    WA, rA = parts(A)
    W, r = parts(psi)
    return 1 - W * (1 / WA + rA - r)


def orbit_F(h, k, l, A, psi, dps):
    """1 - cos theta and D at psi on the orbit through (A, 0), at dps digits."""
    mp.dps = dps
    F = orbit_F_at(h, k, l, mpf(A), mpf(psi))
    h, k, l, cp = mpf(h), mpf(k), mpf(l), mpmath.cos(mpf(psi))
    W = mpmath.sqrt(1 - (h * mpmath.tan(mpf(psi))) ** 2)
    # D = cos^2 psi G (k - G) h^2/cos^4 psi + sin^2 theta W^2 (ws_orbit_point)
    n = k * cp * cp - cp + l
    Gc2 = (1 - l) - (1 - cp) - cp * F
    kGc2 = n + cp * F
    D = Gc2 * kGc2 * h * h / cp ** 4 + F * (2 - F) * W * W
    return F, D


def closed(h, k, l, A):
    """ws_orbit_setup's closure: P(A)^2 > 0, n > 0 on [cos A, 1]."""
    mp.dps = 60
    h, k, l, A = mpf(h), mpf(k), mpf(l), mpf(A)
    cA, sA = mpmath.cos(A), mpmath.sin(A)
    if not (cA * cA - h * h * sA * sA > 0):
        return False
    if not (k * cA * cA - cA + l > 0) or not (k - 1 + l > 0):
        return False
    return 2 * k * cA >= 1 or 2 * k <= 1 or 4 * k * l > 1


def points(A):
    """x (multiples of ulp(A)/2) from the turning point to the top."""
    half = ulp(A) / 2
    out = set()
    for m in range(0, 52, 3):
        eps = (math.pi / 2) * 2.0 ** (-m)
        for e in (eps, 0.7 * eps):
            x = 0.5 * A * (1 - math.cos(e)) if e > 1e-4 else 0.25 * A * e * e
            x = round(x / half) * half
            if x > 0 and 2 * x <= A:
                out.add(x)
    out.add(0.5 * A)  # the top, psi = 0
    res = []
    for x in sorted(out):
        psi = A - 2 * x
        if mpf(psi) != mpf(A) - 2 * mpf(x):
            raise AssertionError('psi not exact')
        res.append((x, psi))
    return res


def models():
    ms = []
    for h in (0.3, 0.77, 1.3949917825336053, 4.5, 14.1, 100.0, 417.8, 1000.0):
        c0 = float(mpf(h) / mpmath.sqrt(1 + mpf(h) ** 2))
        for l in (0.0, 3e-16, 1e-12, 1e-9):
            for d in (1e-14, 1e-9, 1e-5, -1e-13):
                k = float((mpf(c0) - l + d) / mpf(c0) ** 2)
                At = math.atan(1 / h)
                for j in (2, 5, 8, 12):
                    ms.append(('tangency', h, k, l, At * (1 - 10.0 ** -j)))
    for k in (1.2, 1.75, 1.98):
        for h in (1e-8, 1.37e-7, 1e-5, 1e-3, 0.1):
            for l in (0.0, 3e-16, 1e-12):
                mp.dps = 60
                c = (1 + mpmath.sqrt(1 - 4 * mpf(k) * l)) / (2 * k)
                ps = float(mpmath.acos(c))
                for j in (3, 8, 13):
                    ms.append(('saddle', h, k, l, ps * (1 - 10.0 ** -j)))
    return ms


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--out', default='tests/reference/orbit_F_ref.h')
    args = ap.parse_args()
    rows = []
    nmod = 0
    worst = mpf(0)
    for fam, h, k, l, A in models():
        if not closed(h, k, l, A):
            continue
        nmod += 1
        for x, psi in points(A):
            F1, D1 = orbit_F(h, k, l, A, psi, 100)
            F2, D2 = orbit_F(h, k, l, A, psi, 160)
            if not (F2 > 0 and F2 < 1 and D2 > 0):
                continue
            rel = abs(F1 - F2) / F2
            if rel > mpf('1e-40'):
                raise AssertionError('precisions disagree: %r' % ((h, k, l, A, x, rel),))
            worst = max(worst, rel)
            mp.dps = 160
            rows.append((fam, h, k, l, A, x, psi, mpmath.nstr(F2, 20, min_fixed=1, max_fixed=0)))
    with open(args.out, 'w') as f:
        f.write('/* orbit_F_ref.h - GENERATED by tests/reference/gen_orbit_F_ref.py; do not edit.\n')
        f.write(' *\n * Command (from the top of the tree):\n')
        f.write(' *   python3 tests/reference/gen_orbit_F_ref.py\n *\n')
        f.write(' * 1 - cos theta at orbit points (psi = A - 2x exact) next to the tangency\n')
        f.write(' * limit and the saddle, from the first integral at 100 and 160 digits\n')
        f.write(' * (largest relative difference %s); %d orbits, %d points.\n */\n'
                % (mpmath.nstr(worst, 3), nmod, len(rows)))
        f.write('#ifndef WHEELSET_TEST_ORBIT_F_REF_H\n#define WHEELSET_TEST_ORBIT_F_REF_H\n\n')
        f.write('struct orbit_F_ref {\n    int tangency; /* 1: saddle on the tangency limit, 0: saddle at small h */\n')
        f.write('    double h, k, l, A, x, psi, F;\n};\n\n')
        f.write('static const struct orbit_F_ref orbit_F_refs[] = {\n')
        for fam, h, k, l, A, x, psi, F in rows:
            f.write('    { %d, %r, %r, %r, %r, %r, %r, %s },\n'
                    % (1 if fam == 'tangency' else 0, h, k, l, A, x, psi, F))
        f.write('};\n\n#endif\n')
    print('%d orbits, %d points, worst precision difference %s' % (nmod, len(rows), mpmath.nstr(worst, 3)),
          file=sys.stderr)


if __name__ == '__main__':
    main()
