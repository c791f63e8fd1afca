#!/usr/bin/env python3
"""hunting.py - examples/hunting.c through the Python binding.

The standard wheelset of demo.c (R = 0.46 m, r = 0.3 m, d = 0.75 m,
v = 30 m/s) with three tapers: Lorant's linear wavelength, the exact
wavelength lambda(A) at a few yaw amplitudes and the largest amplitude A_max.
Prints the same table as hunting.c (make check-examples compares both with
examples/hunting.expected) and makes the same self-checks.  Errors of the
library arrive as wheelset.WheelsetError subclasses.

Run from the source tree:
    WHEELSET_LIBRARY_PATH=build python3 examples/hunting.py
(the module is found in bindings/python next to this file, or installed)."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'bindings', 'python'))
import wheelset  # noqa: E402

TAPERS = (20.0, 40.0, 80.0)       # 1:N
AMPS_MRAD = (1.0, 5.0, 10.0)


def check(ok, what):
    # not assert: python3 -O would drop it
    if not ok:
        sys.exit('hunting.py: self-check failed: ' + what)


def main():
    head = '%-7s %14s %14s' % ('taper', 'Lorant [m]', 'A_max [mrad]')
    head += ''.join('  lambda(%2.0f mrad)' % a for a in AMPS_MRAD)
    print(head + '  lambda(A_max)')
    for n in TAPERS:
        g = wheelset.Geometry(R=0.46, alpha=math.atan(1.0 / n), r=0.3, d=0.75, v=30.0)
        m = wheelset.model_from_geometry(g)
        a_max = wheelset.max_amplitude(m)
        lambda0 = wheelset.wavelength(g, 0.0)
        h = math.tan(g.alpha)
        dhat = g.d - g.r * math.sin(g.alpha)
        rhat = g.R - h * dhat
        closed = 2.0 * math.pi * dhat * math.sqrt(rhat / (h * g.d))
        check(abs(lambda0 - 2.0 * math.pi * g.v / wheelset.omega_lorant(g)) <= 1e-12 * lambda0,
              'lambda(0) = Lorant for 1:%.0f' % n)
        check(abs(lambda0 - closed) <= 1e-12 * lambda0, 'lambda(0) = closed form for 1:%.0f' % n)
        try:
            wheelset.wavelength(g, a_max * 1.001)
            check(False, 'no orbit above A_max for 1:%.0f' % n)
        except wheelset.DomainError:
            pass
        row = '1:%-5.0f %14.9f %14.9f' % (n, lambda0, a_max * 1e3)
        row += ''.join('  %15.9f' % wheelset.wavelength(g, a * 1e-3) for a in AMPS_MRAD)
        print(row + '  %13.9f' % wheelset.wavelength(g, a_max))
    return 0


if __name__ == '__main__':
    sys.exit(main())
