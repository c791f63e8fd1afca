"""Tests of the ctypes binding (unittest, standard library only).

Run with the library's directory in WHEELSET_LIBRARY_PATH (make check-python
does), or with libwheelset.so.1 installed.  The expected values are computed
here from the header's formulas, independently of the C code."""

import math
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import wheelset as ws  # noqa: E402

STD = dict(R=0.46, alpha=math.atan(1.0 / 40.0), r=0.3, d=0.75, v=30.0)


def close(a, b, rel=1e-12, abs_=0.0):
    return abs(a - b) <= max(rel * max(abs(a), abs(b)), abs_)


def model_py(R, alpha, r, d, v):
    h = math.tan(alpha)
    return h, R / (d * h), r * h / (d * math.sqrt(1 + h * h)), v * h / d


def field_py(m, psi, theta):
    h, k, l, V = m.h, m.k, m.l, m.V
    G = (math.cos(theta) * math.cos(psi) - l) / math.cos(psi) ** 2
    W = math.sqrt(1 - h * h * math.tan(psi) ** 2)
    D = G * (k - G) * h * h + math.sin(theta) ** 2 * W * W
    S = V * W / (math.cos(psi) * D)
    z2 = h * h * math.sin(psi) * (k - G) / (math.cos(psi) ** 2 - h * h * math.sin(psi) ** 2)
    return S, G, (-math.sin(theta) * S, z2 * S), (-math.sin(theta), z2)


class TestLibrary(unittest.TestCase):
    def test_loads_the_soname(self):
        self.assertEqual(os.path.basename(ws.library_path), 'libwheelset.so.1')
        self.assertEqual(ws.version() // 10000, 1)

    def test_strerror(self):
        self.assertEqual(ws.strerror(0), 'success')
        self.assertEqual(ws.strerror(12345), 'unknown error code')
        self.assertIn('domain', ws.strerror(ws.EDOMAIN))

    def test_binds_every_header_function(self):
        header = os.path.join(os.path.dirname(os.path.abspath(__file__)),
                              '..', '..', 'include', 'wheelset.h')
        if not os.path.exists(header):
            self.skipTest('wheelset.h not found next to the binding')
        import re
        names = set()
        with open(header) as f:
            for line in f:
                if 'WHEELSET_API' in line and not line.lstrip().startswith('#'):
                    m = re.search(r'\b(wheelset_\w+)\s*\(', line)
                    if m:
                        names.add(m.group(1)[len('wheelset_'):])
        bound = set(ws._c) | set('rhs_' + n for n in ws._BUILTIN_RHS)
        self.assertEqual(sorted(names - bound), [], 'header functions the binding lacks')

    def test_everything_bound(self):
        # the binding wraps every function of the library it was written for
        self.assertEqual(ws._missing, [], 'functions missing from the library')
        for name in ('model_from_geometry', 'field_X', 'period', 'rk45', 'dop853'):
            self.assertIn(name, ws.available())


class TestModel(unittest.TestCase):
    def setUp(self):
        self.g = ws.Geometry(**STD)
        self.m = ws.model_from_geometry(self.g)

    def test_model(self):
        for got, want in zip((self.m.h, self.m.k, self.m.l, self.m.V), model_py(**STD)):
            self.assertTrue(close(got, want), (got, want))
        self.assertEqual(ws.model_from_geometry(**STD), self.m)
        ws.model_check(self.m)

    def test_errors_are_exceptions(self):
        bad = ws.Geometry(**dict(STD, R=-1.0))
        with self.assertRaises(ws.InvalidArgument) as cm:
            ws.model_from_geometry(bad)
        e = cm.exception
        self.assertEqual(e.code, ws.EINVAL)
        self.assertEqual(e.function, 'wheelset_model_from_geometry')
        self.assertIn(ws.strerror(ws.EINVAL), str(e))
        self.assertIsInstance(e, ValueError)
        with self.assertRaises(ws.DomainError) as cm:
            ws.field_X(self.m, 2.0, 0.0)
        self.assertEqual(cm.exception.code, ws.EDOMAIN)
        with self.assertRaises(ws.InvalidArgument):
            ws.field_X(self.m, float('nan'), 0.0)
        with self.assertRaises(ws.InvalidArgument):
            ws.model_check(ws.Model(h=0.1, k=0.5, l=0.0, V=1.0))
        with self.assertRaises(TypeError):
            ws.omega(self.g)

    def test_fields(self):
        psi, theta = 0.01, 0.0004
        S, G, X, Z = field_py(self.m, psi, theta)
        self.assertTrue(close(ws.speed_S(self.m, psi, theta), S, 1e-11))
        for a, b in zip(ws.field_X(self.m, psi, theta), X):
            self.assertTrue(close(a, b, 1e-11), (a, b))
        for a, b in zip(ws.field_Z(self.m, psi, theta), Z):
            self.assertTrue(close(a, b, 1e-11), (a, b))
        dq = ws.field_Y(self.m, (0.5, 1.0, psi, theta))
        for a, b in zip(dq, (self.m.V / self.m.h, G * S) + X):
            self.assertTrue(close(a, b, 1e-11), (a, b))

    def test_contact_and_phase(self):
        c = ws.contact_solve(self.m, 0.0, 0.0)
        self.assertEqual(c.flags, ws.CONTACT_APEX_OK | ws.CONTACT_BASE_OK)
        self.assertTrue(close(c.chi_l, -c.chi_r))
        self.assertEqual(ws.domain(self.m, 0.0, 0.0) & ws.DOMAIN_PHYSICAL, ws.DOMAIN_PHYSICAL)
        top = ws.apex_curve(self.m, 0.0, 1)
        self.assertTrue(math.isfinite(top))
        self.assertTrue(math.isfinite(ws.base_curve(self.m, 0.0, -1)))
        s = ws.saddles(self.m)
        self.assertIn(len(s), (0, 2))
        if s:
            self.assertTrue(close(s[0], -s[1]))

    def test_analysis(self):
        h, k, l, V = model_py(**STD)
        om = abs(V) / (h * (1 - l) * math.sqrt(k - 1 + l))
        self.assertTrue(close(ws.omega(self.m), om, 1e-13))
        self.assertTrue(close(ws.omega_lorant(self.g), om, 1e-12))
        dhat = STD['d'] - STD['r'] * h / math.sqrt(1 + h * h)
        self.assertTrue(close(ws.omega_klingel(self.g) * math.sqrt(STD['d'] / dhat), om, 1e-12))
        c = ws.cubic_coeffs(self.m)
        self.assertTrue(close(c.omega2, -c.a01 * c.b10, 1e-14))
        self.assertTrue(close(c.omega2, om * om, 1e-12))

    def test_oscillator(self):
        c = ws.cubic_coeffs(self.m)
        psi, psidot = 0.003, 0.02
        p = ws.momentum(c, psi, psidot)
        self.assertTrue(close(p, psidot * math.exp(c.nu * psi * psi)))
        E = ws.energy(c, psi, psidot)
        self.assertTrue(close(ws.hamiltonian(c, psi, p), E, 1e-13))
        self.assertTrue(close(ws.kinetic(c, psi, psidot) + ws.potential(c, psi), E, 1e-13))
        self.assertTrue(close(ws.lagrangian(c, psi, psidot),
                              ws.kinetic(c, psi, psidot) - ws.potential(c, psi), 1e-13, 1e-18))
        dpsi, _ = ws.hamilton_eqs(c, psi, p)
        self.assertTrue(close(dpsi, psidot, 1e-13))
        self.assertTrue(close(ws.beta(c, 0.0), math.sqrt(c.omega2), 1e-14))
        self.assertTrue(close(ws.approx_psi(c, 0.001, 0.0), 0.001, 1e-14))
        with self.assertRaises(ws.DomainError):
            ws.beta(ws.Cubic(omega2=-1.0), 0.0)

    def test_beyond_the_thesis(self):
        self.assertEqual(ws.invariant(self.m, 0.0, 0.0), 1.0)
        om = ws.omega(self.m)
        self.assertTrue(close(ws.period(self.m, 0.0), 2 * math.pi / om, 1e-13))
        A = 0.01
        T = ws.period(self.m, A)
        self.assertTrue(close(ws.wavelength(self.g, A), STD['v'] * T, 1e-13))
        amax = ws.max_amplitude(self.m)
        self.assertGreater(amax, A)
        with self.assertRaises(ws.DomainError):
            ws.period(self.m, 2 * amax)
        self.assertTrue(math.isfinite(ws.equivalent_conicity(self.g)))
        self.assertGreater(ws.kinematic_conicity(self.g, A), 0.0)


class TestIntegrators(unittest.TestCase):
    def setUp(self):
        self.m = ws.model_from_geometry(**STD)

    def test_rk4_harmonic(self):
        y = ws.rk4(lambda t, y: (y[1], -y[0]), [1.0, 0.0], 0.0, math.pi, 200)
        self.assertTrue(close(y[0], -1.0, 1e-8))

    def test_rk45_python_callback(self):
        calls = []

        def f(t, y):
            calls.append(t)
            return [y[1], -y[0]]
        t, y, st = ws.rk45(f, [1.0, 0.0], 0.0, math.pi, rtol=1e-10, atol=1e-12)
        self.assertEqual(t, math.pi)
        self.assertTrue(close(y[0], -1.0, 1e-8), y)
        self.assertEqual(st.nfev, len(calls))
        self.assertGreater(st.naccept, 0)

    def test_rk45_one_hunting_period(self):
        # an independent check of the exact period and of the integrator:
        # after T(A) the orbit through (A, 0) is back at (A, 0)
        A = 0.02
        T = ws.period(self.m, A)

        def X(t, y):
            return ws.field_X(self.m, y[0], y[1])
        for f, model in ((X, None), ('X', self.m)):
            t, y, _ = ws.rk45(f, [A, 0.0], 0.0, T, model=model, rtol=1e-10, atol=1e-13)
            self.assertTrue(close(y[0], A, 1e-7), y)
            self.assertLess(abs(y[1]), 1e-9)
        t, y, _ = ws.dop853('X', [A, 0.0], 0.0, T, model=self.m, rtol=1e-12, atol=1e-15)
        self.assertTrue(close(y[0], A, 1e-9), y)

    def test_callback_exception_propagates(self):
        def f(t, y):
            if t > 0.5:
                raise KeyError('boom')
            return [1.0]
        with self.assertRaises(KeyError) as cm:
            ws.rk45(f, [0.0], 0.0, 1.0)
        self.assertIsInstance(cm.exception.__cause__, ws.CallbackError)
        self.assertEqual(cm.exception.__cause__.code, ws.ECALLBACK)

    def test_outside_domain_at_start_is_callback_error(self):
        def f(t, y):
            raise ws.OutsideDomain()
        with self.assertRaises(ws.CallbackError):
            ws.rk45(f, [0.0], 0.0, 1.0)

    def test_stepper_dense_and_event(self):
        A = 0.02
        T = ws.period(self.m, A)
        s = ws.Stepper('X', [A, 0.0], 0.0, T, model=self.m, rtol=1e-10, atol=1e-13)
        t_prev, crossings = 0.0, []
        while True:
            t, y = s.step()
            ev = s.event(lambda t, y: y[0], t_prev, direction=-1)
            if ev:
                crossings.append(ev[0])
                self.assertEqual(len(s.dense(ev[0])), 2)
            t_prev = t
            if t >= T:
                break
        # psi falls through 0 once per period, a quarter period in
        self.assertEqual(len(crossings), 1)
        self.assertTrue(close(crossings[0], T / 4, 1e-7), (crossings, T))
        self.assertGreater(s.get()[2].naccept, 0)


if __name__ == '__main__':
    prog = unittest.main(exit=False, verbosity=1)
    r = prog.result
    n = r.testsRun
    bad = len(r.failures) + len(r.errors)
    print('check-python: %d tests of the binding (%s): %d passed, %d failed'
          % (n, ws.library_path, n - bad - len(r.skipped), bad))
    sys.exit(0 if r.wasSuccessful() else 1)
