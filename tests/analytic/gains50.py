#!/usr/bin/env python3
"""The 50-digit gains of test_control.c's balancing cases (mpmath).

For the Lund rig's lumped parameters (MODEL.md) and each design below: the
gains L for which det(sI - (A - B L)) is the wanted polynomial
(s^2 + 2 zeta1 w1 s + w1^2)(s^2 + 2 zeta2 w2 s + w2^2), A and B[:, tau_phi]
of eqs. (31)/(33). B has rank one, so the characteristic polynomial is
affine in L: its coefficients at L = 0 and at the four unit vectors give a
4 x 4 linear system for L. This is neither eq. (40)/(41) nor Ackermann's
formula (which tests/analysis/mp_reference.py uses). Run once; paste the
printed initialisers into test_control.c (L50_UPRIGHT, L50_HANGING).
"""
from mpmath import mp, mpf, matrix, lu_solve, eye

mp.dps = 50
ALPHA = mpf('0.0033472')
BETA = mpf('0.003885234375')
GAMMA = mpf('0.002487890625')
DELTA = mpf('0.097624828125')

# name, about, w1, zeta1, w2, zeta2
CASES = [
    ('L50_UPRIGHT', 'upright', '10', '0.7', '5', '0.9'),
    ('L50_HANGING', 'hanging', '5', '0.5', '9', '0.8'),
]


def linear(about):
    k = ALPHA * BETA - GAMMA ** 2
    s = 1 if about == 'upright' else -1
    a = matrix([[0, 1, 0, 0], [0, 0, -DELTA * GAMMA / k, 0], [0, 0, 0, 1],
                [0, 0, s * ALPHA * DELTA / k, 0]])
    b = matrix([0, BETA / k, 0, -s * GAMMA / k])
    return a, b


def charpoly(m):
    """c0..c3 of det(sI - m) = s^4 + c3 s^3 + ... + c0 (Faddeev-LeVerrier)."""
    c = [mpf(0)] * 5
    c[4] = mpf(1)
    mk = matrix(4, 4)
    for k in range(1, 5):
        mk = m * mk + c[5 - k] * eye(4)
        c[4 - k] = -sum((m * mk)[i, i] for i in range(4)) / k
    return c[:4]


def row(v):
    r = matrix(1, 4)
    for j in range(4):
        r[0, j] = v[j]
    return r


def gains(about, w1, z1, w2, z2):
    a, b = linear(about)
    w1, z1, w2, z2 = (mpf(x) for x in (w1, z1, w2, z2))
    a1, b1, a2, b2 = 2 * z1 * w1, w1 ** 2, 2 * z2 * w2, w2 ** 2
    want = [b1 * b2, a1 * b2 + a2 * b1, b1 + b2 + a1 * a2, a1 + a2]
    c0 = charpoly(a)
    g = matrix(4, 4)
    for j in range(4):
        cj = charpoly(a - b * row([1 if q == j else 0 for q in range(4)]))
        for i in range(4):
            g[i, j] = cj[i] - c0[i]
    l = lu_solve(g, matrix([want[i] - c0[i] for i in range(4)]))
    l = [l[j] for j in range(4)]
    residual = max(abs(x - y) for x, y in zip(charpoly(a - b * row(l)), want))
    assert residual < mpf('1e-40'), residual
    return l


for name, about, *design in CASES:
    l = gains(about, *design)
    print('#define %s {%s}' % (name, ', '.join(
        mp.nstr(x, 20, min_fixed=0, max_fixed=0) + 'L' for x in l)))
