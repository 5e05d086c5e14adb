#!/usr/bin/env python3
"""A recording with a closed-form answer, for tests/replay/run.sh.

The model of exact.ini (gamma = 0, no friction) with the pendulum hanging
still: the arm obeys alpha phiddot = tau_u exactly (theta = pi, thetadot = 0
for ever; D11 = alpha there). The input is 0 for the first 0.5 s (the arm
turns at a constant rate, so the rate estimate at the replay's first sample
is exact), then a pseudo-random binary sequence of +-A held for 3 samples
at a time, applied DELAY seconds after its time stamp (zero-order hold, as
a DAC). phi is then piecewise quadratic; it is summed here piece by piece.

usage: gen_exact.py DELAY > recording.csv
"""
import sys

ALPHA = 0.01          # exact.ini
DT = 0.004            # 250 Hz
N = 1001              # 4 s
PHI0, W0 = 0.25, 0.3  # the arm's angle and rate at t = 0
A = 0.001             # input level [N m]


def inputs():
    u, state = [], 0x2b
    for k in range(N):
        if k * DT < 0.5:
            u.append(0.0)
            continue
        if k % 3 == 0:  # a 7-bit maximal-length LFSR, one bit per 3 samples
            bit = ((state >> 6) ^ (state >> 5)) & 1
            state = ((state << 1) | bit) & 0x7f
        u.append(A if state & 1 else -A)
    return u


def main():
    delay = float(sys.argv[1])
    u = inputs()
    times = [float("%.3f" % (k * DT)) for k in range(N)]
    # the applied input's switching times and values: u[k] from t_k + delay
    switches = [(times[k] + delay, u[k]) for k in range(N)]
    phi, w, t_prev, level = PHI0, W0, 0.0, 0.0
    j = 0
    print("t,phi,theta,tau_u")
    for k in range(N):
        t = times[k]
        while j < N and switches[j][0] <= t:
            ts, val = switches[j]
            h = ts - t_prev
            phi += w * h + 0.5 * level / ALPHA * h * h
            w += level / ALPHA * h
            t_prev, level = ts, val
            j += 1
        h = t - t_prev
        x = phi + w * h + 0.5 * level / ALPHA * h * h
        print("%.3f,%.17g,%.17g,%.17g" % (t, x, 3.141592653589793, u[k]))


main()
