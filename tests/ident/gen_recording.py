#!/usr/bin/env python3
"""Simulated real-rig recordings for the identification tests, made
independently of furuta-sim's integrator.

The model is the general rigid body of issue 13 (D11 = alpha + beta_s s^2,
D12 = gamma c, D22 = beta, potential delta c) with Coulomb + viscous
friction on both joints and a DC motor, tau_u = k_t (u - k_m phidot) / R_m:

    row 1: (alpha + beta_s s^2) phiddot + gamma c thetaddot
           + 2 beta_s c s phidot thetadot - gamma s thetadot^2
           = tau_u - tau_c sgn(phidot) - tau_v phidot
    row 2: gamma c phiddot + beta thetaddot - beta_s c s phidot^2 - delta s
           = -tau_c_theta sgn(thetadot) - b_theta thetadot

The input is a pseudo-random binary sequence of +-U volts held for a
random 1..HOLD samples (a DAC's zero-order hold), applied DELAY samples
after it is logged. The integration (scipy's DOP853, rtol 1e-11) is done
piecewise between the input's switches and the joints' reversals (events
phidot = 0, thetadot = 0), so that every piece has a smooth right-hand
side; neither joint sticks with these inputs (checked: the script fails if
a joint would stay at rest).

The log: the angles quantised to COUNTS per revolution at the sample
times, the logged input u, a time stamp column unless --no-time (then the
samples are taken with Gaussian jitter of JITTER seconds about k / RATE,
and the log says nothing about it), optionally theta from hanging and in
degrees, logged velocities as backward differences, and GLITCH rows where
theta reads GLITCH_COUNTS counts off (an encoder glitch).

Usage: gen_recording.py OUT.csv [--key value ...] (see the argparse
options)."""
import argparse
import math
import sys

import numpy as np
from scipy.integrate import solve_ivp


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    for name, default in [
            ("alpha", 4.0679e-4), ("beta", 1.3313e-4), ("beta_s", 1.05e-4),
            ("gamma", 1.3158e-4), ("delta", 0.015186), ("tau_c", 1.5e-3),
            ("tau_v", 4e-4), ("tau_c_theta", 5e-5), ("b_theta", 2e-5),
            ("R_m", 8.4), ("k_t", 0.042), ("k_m", 0.042),
            ("U", 7.0), ("rate", 250.0), ("seconds", 60.0),
            ("jitter", 0.0), ("theta0", math.pi), ("thetadot0", 0.0)]:
        ap.add_argument("--" + name, type=float, default=default)
    ap.add_argument("--hold", type=int, default=4)
    ap.add_argument("--delay", type=int, default=0)
    ap.add_argument("--counts", type=int, default=2048)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--no-time", action="store_true")
    ap.add_argument("--hanging", action="store_true")
    ap.add_argument("--degrees", action="store_true")
    ap.add_argument("--velocities", action="store_true")
    ap.add_argument("--glitch", type=int, action="append", default=[])
    ap.add_argument("--glitch-counts", type=int, default=20)
    ap.add_argument("--arm-locked", action="store_true",
                    help="the arm held at phi = 0, no input: the pendulum "
                         "swings freely; no phi or input column")
    ap.add_argument("--tau", action="store_true",
                    help="log tau_u (from the exact phidot) instead of u")
    a = ap.parse_args()
    rng = np.random.default_rng(a.seed)
    h = 1.0 / a.rate
    n = int(round(a.seconds * a.rate)) + 1
    # the sample instants (jittered when the log has no time stamps)
    tk = np.arange(n) * h
    if a.jitter > 0:
        tk = tk + rng.normal(0.0, a.jitter, n)
        tk[0] = 0.0
        tk = np.maximum.accumulate(tk)
    # the logged input: switches at sample k with a new level held 1..hold
    u_log = np.empty(n)
    k = 0
    level = a.U
    while k < n:
        span = int(rng.integers(1, a.hold + 1))
        level = a.U if rng.random() < 0.5 else -a.U
        u_log[k:k + span] = level
        k += span
    # the applied input: u_log[j] acts on [t_{j+delay}, t_{j+delay+1})
    # (nominal instants: the DAC's clock has no jitter)
    def applied(t):
        j = int(math.floor(t / h + 1e-9)) - a.delay
        return u_log[min(max(j, 0), n - 1)]

    # the pieces end where the applied input changes
    ch = [k for k in range(1, n) if u_log[k] != u_log[k - 1]]
    switch = np.array([] if a.arm_locked
                      else [a.delay * h] + [(k + a.delay) * h for k in ch])

    al, be, bs, ga, de = a.alpha, a.beta, a.beta_s, a.gamma, a.delta

    def rhs(t, x, u, sp, st):
        if a.arm_locked:
            th, thd = x[2], x[3]
            thdd = (-a.tau_c_theta * st - a.b_theta * thd
                    + de * math.sin(th)) / be
            return [0.0, 0.0, thd, thdd]
        phid, th, thd = x[1], x[2], x[3]
        s, c = math.sin(th), math.cos(th)
        tau_u = a.k_t * (u - a.k_m * phid) / a.R_m
        f1 = (tau_u - a.tau_c * sp - a.tau_v * phid
              - 2 * bs * c * s * phid * thd + ga * s * thd * thd)
        f2 = (-a.tau_c_theta * st - a.b_theta * thd
              + bs * c * s * phid * phid + de * s)
        d11, d12, d22 = al + bs * s * s, ga * c, be
        det = d11 * d22 - d12 * d12
        phidd = (d22 * f1 - d12 * f2) / det
        thdd = (d11 * f2 - d12 * f1) / det
        return [phid, phidd, thd, thdd]

    def ev_phid(t, x, *args):
        return x[1]

    def ev_thd(t, x, *args):
        return x[3]

    ev_phid.terminal = not a.arm_locked
    ev_thd.terminal = True
    x = np.array([0.0, 0.0, a.theta0, a.thetadot0])
    t = 0.0
    t_end = tk[-1]
    ts, xs = [], []
    sample = 0
    # the signs at the start: of the velocity, or of where it is going
    sp = 1.0
    st = 1.0 if a.thetadot0 >= 0 else -1.0
    si = 1
    while t < t_end - 1e-12:
        while si < len(switch) and switch[si] <= t + 1e-12:
            si += 1
        t_next = min(switch[si] if si < len(switch) else t_end, t_end)
        u = applied(t + 1e-9)
        if x[1] == 0.0 and not a.arm_locked:
            # slides the way the friction's sign makes consistent, or sticks
            fwd = rhs(t, x, u, 1.0, st)[1] > 0
            back = rhs(t, x, u, -1.0, st)[1] < 0
            if not fwd and not back:
                sys.exit("gen_recording: the arm would stick at t = %g" % t)
            sp = 1.0 if fwd else -1.0
        if x[3] == 0.0:
            fwd = rhs(t, x, u, sp, 1.0)[3] > 0
            back = rhs(t, x, u, sp, -1.0)[3] < 0
            if not fwd and not back:
                sys.exit("gen_recording: the pendulum would stick at t = %g"
                         % t)
            st = 1.0 if fwd else -1.0
        # the next reversal of each joint is against its present sign
        ev_phid.direction = -sp
        ev_thd.direction = -st
        teval = tk[(tk >= t) & (tk <= t_next)]
        if len(teval) == 0 or teval[-1] < t_next:
            teval = np.append(teval, t_next)
        sol = solve_ivp(rhs, (t, t_next), x, method="DOP853", rtol=1e-11,
                        atol=1e-13, t_eval=teval, args=(u, sp, st),
                        events=(ev_thd,) if a.arm_locked
                        else (ev_phid, ev_thd))
        if sol.status < 0:
            sys.exit("gen_recording: the integration failed: " + sol.message)
        for j in range(len(sol.t)):
            if sample < n and sol.t[j] == tk[sample]:
                ts.append(sol.t[j])
                xs.append(sol.y[:, j].copy())
                sample += 1
        if sol.status == 1:
            evs = [None, 0] if a.arm_locked else [0, 1]
            hit = [e for e in evs if e is not None and len(sol.t_events[e])]
            e = hit[0]
            t = sol.t_events[e][0]
            x = np.array(sol.y_events[e][0])
            x[3 if e == evs[1] else 1] = 0.0
        else:
            t = t_next
            x = sol.y[:, -1].copy()
    while sample < n and abs(tk[sample] - t) < 1e-9:
        ts.append(t)
        xs.append(x.copy())
        sample += 1
    if sample != n:
        sys.exit("gen_recording: %d of %d samples" % (sample, n))
    X = np.array(xs)
    q = 2 * math.pi / a.counts if a.counts > 0 else 1.0
    phi = np.round(X[:, 0] / q) * q if a.counts > 0 else X[:, 0]
    theta_counts = np.round(X[:, 2] / q) if a.counts > 0 else X[:, 2]
    for g in a.glitch:
        theta_counts[g] += a.glitch_counts
    theta = theta_counts * q
    tau_u = a.k_t * (u_log - a.k_m * X[:, 1]) / a.R_m
    if a.hanging:
        theta = theta - math.pi
    scale = 180.0 / math.pi if a.degrees else 1.0
    cols = []
    names = []
    if not a.no_time:
        names.append("t")
        cols.append(np.arange(n) * h)
    if a.arm_locked:
        names += ["theta"]
        cols += [theta * scale]
    else:
        names += ["phi", "theta", "tau_u" if a.tau else "u"]
        cols += [phi * scale, theta * scale, tau_u if a.tau else u_log]
    if a.velocities:
        names += ["phidot", "thetadot"]
        cols += [np.concatenate([[0.0], np.diff(phi) / h]),
                 np.concatenate([[0.0], np.diff(theta) / h])]
    with open(a.out, "w") as f:
        f.write(",".join(names) + "\n")
        for i in range(n):
            f.write(",".join("%.17g" % c[i] for c in cols) + "\n")


if __name__ == "__main__":
    main()
