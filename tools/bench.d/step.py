"""tools/bench section "step", through Python: the loops of step.c (the
same scenarios, inputs and arithmetic, so the same final states) through
the binding (tools/python/furuta.py), and the QUBE loop as the common
Python environments integrate it: scipy's odeint called once per step on
the same model (viscous friction, the motor; no stiction, which odeint
cannot locate), at the same tolerances. Not a test; tools/bench runs it
with FURUTA_LIB set and reports its JSON.

    step.py BENCH_D GAINS_JSON REPEATS [--odeint]
"""

import json
import math
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                "python"))
import furuta  # noqa: E402

M64 = (1 << 64) - 1


class SplitMix:   # step.c's splitmix and uniform(), bit for bit
    def __init__(self, seed):
        self.x = seed

    def uniform(self, a):
        self.x = (self.x + 0x9E3779B97F4A7C15) & M64
        z = self.x
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M64
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M64
        z ^= z >> 31
        return a * (2.0 * ((z >> 11) * 2.0 ** -53) - 1.0)


def law(L, y, limit):   # step.c's law()
    e = y[2] - 2.0 * math.pi * math.ceil((y[2] - math.pi) / (2.0 * math.pi))
    u = -(L[0] * y[0] + L[1] * y[1] + L[2] * e + L[3] * y[3])
    return max(-limit, min(u, limit))


def balance(bench_d, L):
    s = furuta.Session(os.path.join(bench_d, "e-step-balance.ini"), period=0.001)
    obs, info = s.reset()
    c0 = time.process_time()
    for k in range(10000):
        obs, info = s.step(law(L, obs, 0.2), h=(k + 1) * 0.001 - k * 0.001)
    cpu = time.process_time() - c0
    s.close()
    return cpu, 10000, list(info["state"])


def qube_inputs(episodes=20, n=500):
    rng = SplitMix(1)
    out = []
    for e in range(episodes):
        y0 = [rng.uniform(0.05), rng.uniform(0.05), math.pi + rng.uniform(0.05),
              rng.uniform(0.05)]
        out.append((y0, [rng.uniform(3.0) for _ in range(n)]))
    return out


def qube(bench_d, plan):
    s = furuta.Session(os.path.join(bench_d, "f-step-qube.ini"), period=0.004)
    ends = []
    c0 = time.process_time()
    for e, (y0, us) in enumerate(plan):
        s.reset(seed=e, state=y0)
        for u in us:
            obs, info = s.step(u)
        ends.append(info["state"])
    cpu = time.process_time() - c0
    s.close()
    return cpu, sum(len(us) for _, us in plan), [list(y) for y in ends]


def qube_odeint(plan):
    """The same episodes with odeint once per step (the common Python
    environments' method), f-step-qube.ini's model and tolerances."""
    from scipy.integrate import odeint
    alpha, beta, beta_s = 2.3059791666666667e-4, 1.33128e-4, 9.9846e-5
    gamma, delta, b_theta, tau_v = 1.3158e-4, 0.01518588, 0.0005, 0.0015
    R_m, k_t, k_m = 8.4, 0.042, 0.042

    def f(y, t, u):
        _, phid, th, thd = y
        s, c = math.sin(th), math.cos(th)
        tau_phi = k_t * (u - k_m * phid) / R_m - tau_v * phid
        r1 = tau_phi - 2.0 * beta_s * s * c * thd * phid + gamma * s * thd * thd
        r2 = -b_theta * thd + beta_s * s * c * phid * phid + delta * s
        a11, a12 = alpha + beta_s * s * s, gamma * c
        det = a11 * beta - a12 * a12
        return [phid, (beta * r1 - a12 * r2) / det, thd, (a11 * r2 - a12 * r1) / det]

    ends = []
    c0 = time.process_time()
    for y0, us in plan:
        y = y0
        for u in us:
            y = odeint(f, y, [0.0, 0.004], args=(u,), rtol=1e-10, atol=1e-12)[1]
        ends.append(list(y))
    cpu = time.process_time() - c0
    return cpu, sum(len(us) for _, us in plan), ends


def main(argv):
    bench_d, L, repeats = argv[0], json.loads(argv[1]), int(argv[2])
    out = {}
    best = min((balance(bench_d, L) for _ in range(repeats)), key=lambda r: r[0])
    out["balance"] = {"cpu_s": best[0], "steps": best[1],
                      "us_per_step": best[0] / best[1] * 1e6, "y_end": best[2]}
    plan = qube_inputs()
    best = min((qube(bench_d, plan) for _ in range(repeats)), key=lambda r: r[0])
    out["qube"] = {"cpu_s": best[0], "steps": best[1],
                   "us_per_step": best[0] / best[1] * 1e6, "y_end": best[2][-1]}
    if "--odeint" in argv:
        short = plan[:4]   # odeint is slow: 4 episodes, 2000 steps
        cpu, n, ends = qube_odeint(short)
        diff = max(abs(a - b) for ya, yb in zip(ends, best[2][:4]) for a, b in zip(ya, yb))
        out["qube_odeint"] = {"cpu_s": cpu, "steps": n, "us_per_step": cpu / n * 1e6,
                              "episodes": len(short), "max_end_difference": diff}
    json.dump(out, sys.stdout)
    print()


if __name__ == "__main__":
    main(sys.argv[1:])
