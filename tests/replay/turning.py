#!/usr/bin/env python3
"""Closed-form turning points of a pendulum with Coulomb friction alone
(gamma = 0, the arm at rest), for tests/replay/run.sh.

With psi = theta - pi (from hanging) and V = delta cos(theta) = -delta
cos(psi), a half swing from the turning point a_k to the next, a_{k+1} on
the other side, travels a_k + a_{k+1}, so the friction's work gives

    delta (cos a_{k+1} - cos a_k) = tau_c (a_k + a_{k+1})

(solved here by bisection), until delta sin a_k <= tau_c: stuck there.

usage: turning.py A0 DELTA TAU_C  -> the amplitudes a_1, a_2, ... (the
                                     stuck one last), one a line
"""
import math
import sys


def main():
    a, delta, tau_c = (float(x) for x in sys.argv[1:4])
    while delta * math.sin(a) > tau_c:
        lo, hi = 0.0, a
        def f(b):
            return delta * (math.cos(b) - math.cos(a)) - tau_c * (a + b)
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            if f(mid) > 0:
                lo = mid
            else:
                hi = mid
        a = 0.5 * (lo + hi)
        print("%.17g" % a)


main()
