#!/usr/bin/env python3
"""
cubic_coeffs.py -- symbolic derivation of the third-order Taylor coefficients
of the (constraint-consistent) wheelset vector field at the origin, and of the
derived normal-form quantities omega2, mu, nu (thesis eq. 3.2.16).

Model (dimensionless, parameters h>0, k, l, V, with 1-l>0, k-1+l>0):
    G  = (cos(theta)*cos(psi) - l)/cos(psi)**2
    W  = sqrt(1 - h**2*tan(psi)**2)
    D  = G*(k - G)*h**2 + sin(theta)**2*W**2
    S  = V*W/(cos(psi)*D)
    X1 = -sin(theta)*S
    X2 = h**2*sin(psi)*(k - G)/(cos(psi)**2 - h**2*sin(psi)**2)*S
Printed (thesis) field, for comparison:
    Sp = V/D, X1p = -sin(theta)*Sp,
    X2p = h**2*sin(psi)/(1 - h**2*tan(psi)**2)*(k - G)*Sp

a_ij = 1/(i! j!) d^i/dpsi^i d^j/dtheta^j X1(0,0), b_ij likewise for X2.
    omega2 = -a01*b10
    mu     = -(a01*b30 + a21*b10)
    nu     = -(b12/a01 + 3*a03*b10/a01**2 + 2*a21/a01)

Method: substitute psi = e*p, theta = e*q, series-expand in e to O(e^4),
read off coefficients of p^i q^j, cancel/factor each rational function.
Verification: (a) against mpmath.diff (mp.dps = 50) of the field itself,
(b) the relations between correct and printed mu, nu, (c) the small-h
expansion in physical parameters R, r, d.  Also: Taylor coefficients of S^2.

Run (from the repo root):
    python3 tests/derive/cubic_coeffs.py > tests/derive/cubic_coeffs.out
"""
import sympy as sp
import mpmath as mpm

h, k, l, V = sp.symbols('h k l V', positive=True)
psi, theta, e, p, q = sp.symbols('psi theta e p q')
R, r, d = sp.symbols('R r d', positive=True)

ORDER = 4  # keep terms up to e^3


def field(psi, theta, h, k, l, V, cos, sin, tan, sqrt, printed=False):
    G = (cos(theta)*cos(psi) - l)/cos(psi)**2
    W = sqrt(1 - h**2*tan(psi)**2)
    D = G*(k - G)*h**2 + sin(theta)**2*W**2
    if printed:
        S = V/D
        X1 = -sin(theta)*S
        X2 = h**2*sin(psi)/(1 - h**2*tan(psi)**2)*(k - G)*S
    else:
        S = V*W/(cos(psi)*D)
        X1 = -sin(theta)*S
        X2 = h**2*sin(psi)*(k - G)/(cos(psi)**2 - h**2*sin(psi)**2)*S
    return X1, X2, S


def sym_field(printed=False):
    return field(e*p, e*q, h, k, l, V, sp.cos, sp.sin, sp.tan, sp.sqrt,
                 printed=printed)


def taylor_coeffs(expr, maxdeg=3):
    """Coefficients c[(i,j)] of p^i q^j (i+j <= maxdeg) of expr(e p, e q)."""
    ser = sp.series(expr, e, 0, maxdeg + 1).removeO()
    ser = sp.expand(ser)
    out = {}
    for n in range(maxdeg + 1):
        cn = sp.expand(ser.coeff(e, n))
        if cn == 0:
            continue
        poly = sp.Poly(cn, p, q)
        for (i, j), c in poly.terms():
            out[(i, j)] = sp.factor(sp.cancel(c))
    return out


def derived(a, b):
    a01, a03, a21 = a[(0, 1)], a[(0, 3)], a[(2, 1)]
    b10, b30, b12 = b[(1, 0)], b[(3, 0)], b[(1, 2)]
    omega2 = -a01*b10
    mu = -(a01*b30 + a21*b10)
    nu = -(b12/a01 + 3*a03*b10/a01**2 + 2*a21/a01)
    return omega2, mu, nu


def banner(s):
    print()
    print('=' * 78)
    print(s)
    print('=' * 78)


# --------------------------------------------------------------------------
# 1. symbolic derivation
# --------------------------------------------------------------------------
X1, X2, S = sym_field()
A = taylor_coeffs(X1)
B = taylor_coeffs(X2)
X1p, X2p, Sp = sym_field(printed=True)
Ap = taylor_coeffs(X1p)
Bp = taylor_coeffs(X2p)

banner('1. Taylor coefficients of the constraint-consistent field')
print('nonzero a_ij:', sorted(kk for kk, v in A.items() if v != 0))
print('nonzero b_ij:', sorted(kk for kk, v in B.items() if v != 0))

one_l, kl, h2 = sp.symbols('one_l kl h2', positive=True)
# substitution to the shared-subexpression form: l -> 1 - one_l, k -> kl + one_l
to_short = {l: 1 - one_l, k: kl + one_l}


def short(expr):
    ex = sp.factor(sp.cancel(expr.subs(to_short)))
    ex = ex.subs(h**2, h2)
    ex = sp.factor(ex)
    return ex


coeffs = {}
for name, tbl, key in [('a01', A, (0, 1)), ('b10', B, (1, 0)),
                       ('a03', A, (0, 3)), ('a21', A, (2, 1)),
                       ('b30', B, (3, 0)), ('b12', B, (1, 2))]:
    coeffs[name] = tbl[key]

omega2, mu, nu = derived(A, B)
omega2, mu, nu = [sp.factor(sp.cancel(x)) for x in (omega2, mu, nu)]
coeffs['omega2'] = omega2
coeffs['mu'] = mu
coeffs['nu'] = nu
mu_over_omega2 = sp.factor(sp.cancel(mu/omega2))
coeffs['mu/omega2'] = mu_over_omega2

# sanity: known a01, b10
assert sp.simplify(coeffs['a01'] + V/(h**2*(1 - l)*(k - 1 + l))) == 0
assert sp.simplify(coeffs['b10'] - V/(1 - l)) == 0
print('check a01 = -V/(h^2 (1-l)(k-1+l)):  OK')
print('check b10 = V/(1-l):                OK')

print()
print('Shared subexpressions (C):')
print('  const double one_l = 1.0 - l;       /* 1-l   */')
print('  const double kl    = k - 1.0 + l;   /* k-1+l */')
print('  const double h2    = h*h;')
for name in ['a01', 'b10', 'a03', 'a21', 'b30', 'b12',
             'omega2', 'mu', 'nu', 'mu/omega2']:
    ex = coeffs[name]
    print()
    print(f'{name} =')
    print('  sympy (h,k,l,V):     ', ex)
    sh = short(ex)
    print('  sympy (one_l,kl,h2): ', sh)
    print('  C:  ', sp.ccode(sh))

# Hand-arranged forms (cheap, no catastrophic cancellation for small h, l;
# note 1-2l = 2*one_l-1 and 2+l = 3-one_l are written in terms of l).
# Each one is checked symbolically against the derived expression.
banner('1b. recommended C forms (checked symbolically against the above)')
hb, kb, lb, Vb = sp.symbols('h k l V', positive=True)
ol, kk_, hh2 = 1 - l, k - 1 + l, h**2
recommended = [
    ('a01', -V/(hh2*kk_*ol),
     '-V/(h2*kl*one_l)'),
    ('b10', V/ol,
     'V/one_l'),
    ('a03', V*(6 + hh2*(3*ol - (2 + l)*kk_))/(6*hh2*hh2*kk_*kk_*ol*ol),
     'V*(6.0 + h2*(3.0*one_l - (2.0 + l)*kl))/(6.0*h2*h2*kl*kl*one_l*one_l)'),
    ('a21', V*(hh2 - l/ol - (1 - 2*l)/kk_)/(2*hh2*kk_*ol),
     'V*(h2 - l/one_l - (1.0 - 2.0*l)/kl)/(2.0*h2*kl*one_l)'),
    ('b30', V*((2 + 3*hh2)*ol + 3)/(6*ol*ol),
     'V*((2.0 + 3.0*h2)*one_l + 3.0)/(6.0*one_l*one_l)'),
    ('b12', V*(hh2*kk_ - 2)/(2*hh2*kk_*ol*ol),
     'V*(h2*kl - 2.0)/(2.0*h2*kl*one_l*one_l)'),
    ('omega2', V**2/(hh2*kk_*ol*ol),
     'V*V/(h2*kl*one_l*one_l)'),
    ('mu/omega2', 1/ol - sp.Rational(1, 6) + (1 - 2*l)/(2*kk_),
     '1.0/one_l - 1.0/6.0 + (1.0 - 2.0*l)/(2.0*kl)'),
    ('mu', V**2/(hh2*kk_*ol*ol)*(1/ol - sp.Rational(1, 6) + (1 - 2*l)/(2*kk_)),
     'omega2*(1.0/one_l - 1.0/6.0 + (1.0 - 2.0*l)/(2.0*kl))'),
    ('nu', 1 - hh2*(kk_ + 1)/2 + (2*hh2*kk_ - 5)/ol - (1 - 2*l)/kk_,
     '1.0 - 0.5*h2*(kl + 1.0) + (2.0*h2*kl - 5.0)/one_l - (1.0 - 2.0*l)/kl'),
]
print('  const double one_l = 1.0 - l, kl = k - 1.0 + l, h2 = h*h;')
for nm, ex, cstr in recommended:
    okr = sp.cancel(ex - coeffs[nm]) == 0
    # also check the C string itself, parsed back with sympy
    loc = {'one_l': 1 - l, 'kl': k - 1 + l, 'h2': h**2, 'h': h, 'k': k,
           'l': l, 'V': V, 'omega2': coeffs['omega2']}
    okc = sp.cancel(sp.nsimplify(sp.sympify(cstr, locals=loc), rational=True)
                    - coeffs[nm]) == 0
    print(f'  {nm:9s} = {cstr};   [{"verified" if okr and okc else "MISMATCH"}]')

# --------------------------------------------------------------------------
# 2a. verification against mpmath numerical differentiation
# --------------------------------------------------------------------------
mpm.mp.dps = 50


def num_field(hv, kv, lv, Vv, printed=False):
    def f1(ps, th):
        return field(ps, th, hv, kv, lv, Vv, mpm.cos, mpm.sin, mpm.tan,
                     mpm.sqrt, printed)[0]

    def f2(ps, th):
        return field(ps, th, hv, kv, lv, Vv, mpm.cos, mpm.sin, mpm.tan,
                     mpm.sqrt, printed)[1]

    def fS2(ps, th):
        return field(ps, th, hv, kv, lv, Vv, mpm.cos, mpm.sin, mpm.tan,
                     mpm.sqrt, printed)[2]**2
    return f1, f2, fS2


def num_coeffs(hv, kv, lv, Vv, printed=False):
    f1, f2, _ = num_field(hv, kv, lv, Vv, printed)

    def tc(f, i, j):
        return mpm.diff(f, (0, 0), (i, j)) / (mpm.factorial(i)*mpm.factorial(j))
    c = {'a01': tc(f1, 0, 1), 'a03': tc(f1, 0, 3), 'a21': tc(f1, 2, 1),
         'b10': tc(f2, 1, 0), 'b30': tc(f2, 3, 0), 'b12': tc(f2, 1, 2)}
    c['omega2'] = -c['a01']*c['b10']
    c['mu'] = -(c['a01']*c['b30'] + c['a21']*c['b10'])
    c['nu'] = -(c['b12']/c['a01'] + 3*c['a03']*c['b10']/c['a01']**2
                + 2*c['a21']/c['a01'])
    return c


def real_wheelset(conicity=mpm.mpf(1)/40, Rv=mpm.mpf('0.46'),
                  rv=mpm.mpf('0.3'), dv=mpm.mpf('0.75'), vv=mpm.mpf(30)):
    hv = conicity
    return (hv, Rv/(dv*hv), rv*hv/(dv*mpm.sqrt(1 + hv**2)), vv*hv/dv)


PARAMS = [
    ('(0.5,1.36,0.1,1.0)', (mpm.mpf('0.5'), mpm.mpf('1.36'), mpm.mpf('0.1'),
                            mpm.mpf('1.0'))),
    ('(0.5,1.36,0.2,1.0)', (mpm.mpf('0.5'), mpm.mpf('1.36'), mpm.mpf('0.2'),
                            mpm.mpf('1.0'))),
    ('real wheelset', real_wheelset()),
    ('(0.2,3.0,0.3,2.5)', (mpm.mpf('0.2'), mpm.mpf('3.0'), mpm.mpf('0.3'),
                           mpm.mpf('2.5'))),
]

NAMES = ['a01', 'b10', 'a03', 'a21', 'b30', 'b12', 'omega2', 'mu', 'nu']
lamb = {nm: sp.lambdify((h, k, l, V), coeffs[nm], modules='mpmath')
        for nm in NAMES}

banner('2a. closed forms vs mpmath.diff of the field (mp.dps = 50)')
hv, kv, lv, Vv = real_wheelset()
print('real wheelset: conicity h=1/40, R=0.46, r=0.3, d=0.75, v=30')
print('  k = R/(d h) =', mpm.nstr(kv, 25))
print('  l = r h/(d sqrt(1+h^2)) =', mpm.nstr(lv, 25))
print('  V = v h/d =', mpm.nstr(Vv, 25))
numres = {}
maxdev = {nm: mpm.mpf(0) for nm in NAMES}
for label, pv in PARAMS:
    c = num_coeffs(*pv)
    numres[label] = c
    print(f'\n{label}:')
    for nm in NAMES:
        cf = lamb[nm](*pv)
        dev = abs(cf - c[nm])/abs(c[nm])
        maxdev[nm] = max(maxdev[nm], dev)
        print(f'  {nm:7s} rel.dev = {mpm.nstr(dev, 3)}')
print('\nmax relative deviation over all parameter sets:')
allok = True
for nm in NAMES:
    ok = maxdev[nm] < mpm.mpf('1e-30')
    allok &= ok
    print(f'  {nm:7s} {mpm.nstr(maxdev[nm], 3):>10s}  {"OK" if ok else "FAIL"}')
print('2a overall:', 'PASS' if allok else 'FAIL')

# --------------------------------------------------------------------------
# 2b. correct vs printed
# --------------------------------------------------------------------------
banner('2b. relations between correct and printed mu, nu')
omega2p, mup, nup = [sp.factor(sp.cancel(x)) for x in derived(Ap, Bp)]
print('printed field coefficients:')
for nm, tbl, key in [('a01', Ap, (0, 1)), ('b10', Bp, (1, 0)),
                     ('a03', Ap, (0, 3)), ('a21', Ap, (2, 1)),
                     ('b30', Bp, (3, 0)), ('b12', Bp, (1, 2))]:
    print(f'  {nm}_printed =', tbl[key])
print('  omega2_printed =', omega2p)
print('  mu_printed     =', mup)
print('  nu_printed     =', nup)
print('omega2_correct - omega2_printed =', sp.cancel(omega2 - omega2p))
dmu = sp.factor(sp.cancel(mu - mup - (2 - h**2)*omega2))
dnu = sp.factor(sp.cancel(nu - nup + (1 - h**2)))
print('mu_correct - mu_printed - (2-h^2)*omega2 =', dmu)
print('  => claim mu_correct = mu_printed + (2-h^2)*omega2 :',
      'HOLDS exactly' if dmu == 0 else 'DOES NOT HOLD')
print('nu_correct - nu_printed + (1-h^2) =', dnu)
print('  => claim nu_correct = nu_printed - (1-h^2) :',
      'HOLDS exactly' if dnu == 0 else 'DOES NOT HOLD')
print('actual mu_correct - mu_printed =', sp.factor(sp.cancel(mu - mup)))
print('actual (mu_correct - mu_printed)/omega2 =',
      sp.factor(sp.cancel((mu - mup)/omega2)))
print('actual nu_correct - nu_printed =', sp.factor(sp.cancel(nu - nup)))
# numerical cross-check of the printed relations with mpmath
print('numerical check (mpmath.diff of both fields):')
for label, pv in PARAMS:
    c = numres[label]
    cp = num_coeffs(*pv, printed=True)
    hh = pv[0]
    r1 = c['mu'] - cp['mu'] - (2 - hh**2)*c['omega2']
    r2 = c['nu'] - cp['nu'] + (1 - hh**2)
    print(f'  {label:20s} mu residual {mpm.nstr(r1, 3):>10s}   '
          f'nu residual {mpm.nstr(r2, 3):>10s}')

# --------------------------------------------------------------------------
# 2c. small-h expansion in physical parameters
# --------------------------------------------------------------------------
banner('2c. small-h expansion (k = R/(d h), l = r h/(d sqrt(1+h^2)))')
phys = {k: R/(d*h), l: r*h/(d*sp.sqrt(1 + h**2))}
muw_h = sp.series(mu_over_omega2.subs(phys), h, 0, 3).removeO()
nu_h = sp.series(nu.subs(phys), h, 0, 3).removeO()
muw_h = sp.collect(sp.expand(muw_h), h, sp.factor)
nu_h = sp.collect(sp.expand(nu_h), h, sp.factor)
print('mu/omega2 =', muw_h, '+ O(h^3)')
print('nu        =', nu_h, '+ O(h^3)')
claim_muw = sp.Rational(5, 6) + (2*r*R + d**2)*h/(2*R*d)
claim_nu = -4 + (3*R**2 - 10*r*R - 2*d**2)*h/(2*R*d)
dm = sp.simplify(sp.expand(muw_h - claim_muw).coeff(h, 0)) == 0 and \
    sp.simplify(sp.expand(muw_h - claim_muw).coeff(h, 1)) == 0
dn = sp.simplify(sp.expand(nu_h - claim_nu).coeff(h, 0)) == 0 and \
    sp.simplify(sp.expand(nu_h - claim_nu).coeff(h, 1)) == 0
print('claim mu/omega2 = 5/6 + (2 r R + d^2) h/(2 R d) + O(h^2):',
      'HOLDS' if dm else 'DOES NOT HOLD')
print('claim nu = -4 + (3R^2 - 10 r R - 2 d^2) h/(2 R d) + O(h^2):',
      'HOLDS' if dn else 'DOES NOT HOLD')

# --------------------------------------------------------------------------
# 3. reference table from mpmath numerical differentiation
# --------------------------------------------------------------------------
banner('3. reference values (mpmath.diff, mp.dps=50), 25 significant digits')
for label, pv in PARAMS:
    print(f'\n{label}: h={mpm.nstr(pv[0], 25)} k={mpm.nstr(pv[1], 25)} '
          f'l={mpm.nstr(pv[2], 25)} V={mpm.nstr(pv[3], 25)}')
    c = numres[label]
    for nm in NAMES:
        print(f'  {nm:7s} = {mpm.nstr(c[nm], 25, min_fixed=-1, max_fixed=0)}')

# --------------------------------------------------------------------------
# 4. Taylor coefficients of S^2
# --------------------------------------------------------------------------
banner('4. Taylor coefficients of S^2 = c00 + c20 psi^2 + c02 theta^2 + ...')
CS = taylor_coeffs(S**2, maxdeg=2)
for key in [(0, 0), (2, 0), (0, 2)]:
    ex = CS.get(key, 0)
    print(f'c{key[0]}{key[1]} =', ex)
    print('   C: ', sp.ccode(short(ex)))
a01, a03, a21 = coeffs['a01'], coeffs['a03'], coeffs['a21']
print('identities: c00 = a01^2:', sp.cancel(CS[(0, 0)] - a01**2) == 0,
      '| c20 = 2 a01 a21:', sp.cancel(CS[(2, 0)] - 2*a01*a21) == 0,
      '| c02 = a01^2/3 + 2 a01 a03:',
      sp.cancel(CS[(0, 2)] - a01**2/3 - 2*a01*a03) == 0)
print('other coefficients up to order 2 zero:',
      all(v == 0 for kk, v in CS.items() if kk not in [(0, 0), (2, 0), (0, 2)]))
# numerical check
for label, pv in PARAMS[:1] + PARAMS[2:3]:
    _, _, fS2 = num_field(*pv)
    for key in [(0, 0), (2, 0), (0, 2)]:
        nv = mpm.diff(fS2, (0, 0), key)/(mpm.factorial(key[0])*mpm.factorial(key[1]))
        cv = sp.lambdify((h, k, l, V), CS[key], modules='mpmath')(*pv)
        print(f'  {label}: c{key[0]}{key[1]} rel.dev vs mpmath = '
              f'{mpm.nstr(abs(cv - nv)/abs(nv), 3)}')
