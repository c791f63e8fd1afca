#!/usr/bin/env python3
"""
slope_identity.py -- symbolic check of the identities behind
src/period_slope.c (ws_margins_slope): along an orbit of the first integral
the apex and base-circle margins have the signs of closed-form functions of
P = cos(psi) W alone.

With c = cos psi, u = cos theta, B = 1 + h^2, P^2 = B c^2 - h^2 and the
first integral of src/invariant.c,
    I = u/W - kap (1/P - 1) + (l/h)(atan(1/h) - atan(P/h)),  W = P/c,
    kap = l + k h^2/B,
solving for u gives c u = kap + P beta(P) with
    beta(P) = I - kap - (l/h)(atan(1/h) - atan(P/h)),  beta'(P) = l/(h^2 + P^2).
The margins times P^2 are X - Y, Y = P c sin(theta)/h, with
    apex: X = n(c) + c (1 - u),  n(c) = k c^2 - c + l,
    base: X = c u - l - k h^2 (1 - c^2)    (cos^2 psi G - k h^2 sin^2 psi),
and the claims checked here are
    X_apex = P (k P/B - beta),   X_base = P (k h^2 P/B + beta),
    h^2 (X^2 - Y^2)/P^2 = (P^2 + h^2) Q + C2 P^2 + C1 P beta + C0,
    Q = beta^2 - (B - h^2 k^2)/B^2,  C0 = l (l + 2 k h^2/B),
    apex: C2 = 0, C1 = 2 l;   base: C2 = k^2 h^2 (h^2 - 1)/B, C1 = 2 (k h^2 + l).
Then a numerical check on orbits: E from the margins at points of a level
set (theta solved from I(psi, theta) = I(A, 0) with mpmath at 50 digits)
against the closed form with beta from the turning point.

Run (from the repo root):
    python3 tests/derive/slope_identity.py > tests/derive/slope_identity.out
"""
import random

import sympy as sp
import mpmath as mp

P, h, k, l, beta, Ic = sp.symbols('P h k l beta I', positive=True)
B = 1 + h**2
kap = l + k * h**2 / B
c = sp.sqrt((P**2 + h**2) / B)
u = (kap + P * beta) / c
Y2 = P**2 * c**2 * (1 - u**2) / h**2
n = k * c**2 - c + l
Xa = n + c * (1 - u)
Xb = c * u - l - k * h**2 * (1 - c**2)
Q = beta**2 - (B - h**2 * k**2) / B**2
C0 = l * (l + 2 * k * h**2 / B)
Ea = (P**2 + h**2) * Q + 2 * l * P * beta + C0
Eb = (P**2 + h**2) * Q + k**2 * h**2 * (h**2 - 1) / B * P**2 + 2 * (k * h**2 + l) * P * beta + C0

print("X_apex - P (k P/B - beta) =", sp.simplify(sp.expand(Xa - P * (k * P / B - beta))))
print("X_base - P (k h^2 P/B + beta) =", sp.simplify(sp.expand(Xb - P * (k * h**2 * P / B + beta))))
print("h^2 (X_apex^2 - Y^2)/P^2 - E_apex =", sp.simplify(sp.expand(h**2 * (Xa**2 - Y2) / P**2 - Ea)))
print("h^2 (X_base^2 - Y^2)/P^2 - E_base =", sp.simplify(sp.expand(h**2 * (Xb**2 - Y2) / P**2 - Eb)))

# u from the first integral: c u = kap + P beta(P)
W = P / c
betaP = Ic - kap - (l / h) * (sp.atan(1 / h) - sp.atan(P / h))
I_expr = u.subs(beta, betaP) / W - kap * (1 / P - 1) + (l / h) * (sp.atan(1 / h) - sp.atan(P / h))
print("I(u(beta(P))) - I =", sp.simplify(I_expr - Ic))
print("beta'(P) - l/(h^2 + P^2) =", sp.simplify(sp.diff(betaP, P) - l / (h**2 + P**2)))

# numerically, on level sets
mp.mp.dps = 50
random.seed(26)
worst = mp.mpf(0)
for trial in range(40):
    hh = mp.mpf(10) ** random.uniform(-2, 2)
    ll = mp.mpf(10) ** random.uniform(-16, -0.5) if trial % 4 else mp.mpf(0)
    kk = (1 - ll) + mp.mpf(10) ** random.uniform(-6, 1)
    BB = 1 + hh**2
    kp = ll + kk * hh**2 / BB

    def inv(psi, th):
        cc = mp.cos(psi)
        PP = mp.sqrt(BB * cc**2 - hh**2)
        return mp.cos(th) * cc / PP - kp * (1 / PP - 1) + (ll / hh) * (mp.atan(1 / hh) - mp.atan(PP / hh))

    A = mp.atan(1 / hh) * random.uniform(0.05, 0.6)
    I0 = inv(A, 0)
    PA = mp.sqrt(BB * mp.cos(A)**2 - hh**2)
    bA = (mp.cos(A) - kp) / PA
    for j in range(1, 6):
        psi = A * (1 - mp.mpf(j) / 6)
        cc = mp.cos(psi)
        PP = mp.sqrt(BB * cc**2 - hh**2)
        # cos theta from the level set (linear in cos theta)
        ct = (I0 + kp * (1 / PP - 1) - (ll / hh) * (mp.atan(1 / hh) - mp.atan(PP / hh))) * PP / cc
        if not (-1 < ct < 1):
            continue
        st = mp.sqrt(1 - ct**2)
        YY = PP * cc * st / hh
        XA = kk * cc**2 - cc + ll + cc * (1 - ct)
        XB = cc * ct - ll - kk * hh**2 * mp.sin(psi)**2
        bP = bA + (ll / hh) * (mp.atan(PP / hh) - mp.atan(PA / hh))
        QQ = bP**2 - (BB - hh**2 * kk**2) / BB**2
        c0 = ll * (ll + 2 * kk * hh**2 / BB)
        EA = (PP**2 + hh**2) * QQ + 2 * ll * PP * bP + c0
        EB = EA + kk * hh**2 * PP * (kk * (hh**2 - 1) * PP / BB + 2 * bP)
        for E, X in ((EA, XA), (EB, XB)):
            ref = hh**2 * (X**2 - YY**2) / PP**2
            scale = hh**2 * (X**2 + YY**2) / PP**2
            worst = max(worst, abs(E - ref) / scale)
print("largest |E - h^2 (X^2 - Y^2)/P^2| / h^2 (X^2 + Y^2)/P^2 on 40 orbits:", mp.nstr(worst, 3))
