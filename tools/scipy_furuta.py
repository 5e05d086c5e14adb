#!/usr/bin/python3
"""scipy_furuta.py: the Furuta pendulum with exact stick-slip friction,
solved with SciPy's solve_ivp (DOP853 and its event location).

An independent implementation, written from ../shared/MODEL.md and the
README's description of the scenario and CSV formats (not from furuta-sim's
C code). It is what a user would write instead of furuta-sim, and tools/bench
runs it side by side with furuta-sim: for the speed ratio, and as a
cross-check of the event times and the trajectory.

    /usr/bin/python3 tools/scipy_furuta.py [--set SECTION.KEY=VALUE ...]
        [--events FILE] [--stats] SCENARIO.ini > out.csv

The right-hand side is D(theta)^-1 (tau - C qdot - G) of eq. (19), solved as
a 2x2 system (not eq. (24) typed in again: a second route to the same
equations). The arm joint's friction is the hybrid model of MODEL.md
("Exact stick-slip"): modes slipping forward (+1), backward (-1) and stuck
(0), each with its smooth right-hand side; solve_ivp is restarted at each
switch, which a terminal event locates:
  - slipping, phidot reaches 0: phidot is set to exactly 0; the arm sticks if
    |tau_stick| <= tau_s, else slips on the way tau_stick pushes (cause
    `reversal` when that is the other way);
  - stuck, |tau_stick| reaches tau_s: breakaway the way tau_stick pushes.
  - at t = 0 with phidot = 0, the arm starts stuck only if |tau_stick| < tau_s
    (strictly).
While stuck phidot = phiddot = 0, the pendulum swings alone,
thetaddot = (delta sin(theta) + tau_theta) / beta, and the friction torque is
the constraint torque tau_stick = tau_u - gamma cos(theta) thetaddot
+ gamma sin(theta) thetadot^2.

Supported: [model] physical or lumped set and b_theta; [friction] none,
viscous, coulomb (breakaway at tau_c), stiction; [input] none, constant;
[solver] t_end, rtol, atol, max_step (method is ignored: always DOP853);
[output] dt, columns, precision. Anything else is an error (exit 2).
Exit status: 0 ok, 2 bad scenario or command line, 3 solver failure.
"""

import math
import sys

import numpy as np
from scipy.integrate import solve_ivp

# ---------------------------------------------------------------- scenario

DEFAULTS = {
    ("model", "g"): "9.81",
    ("model", "b_theta"): "0",
    ("friction", "model"): "none",
    ("friction", "tau_v"): "0",
    ("initial", "phi"): "0",
    ("initial", "phidot"): "0",
    ("initial", "theta"): "0",
    ("initial", "thetadot"): "0",
    ("input", "type"): "none",
    ("solver", "method"): "adams",
    ("solver", "rtol"): "1e-10",
    ("solver", "atol"): "1e-12",
    ("solver", "max_step"): "0",
    ("output", "dt"): "0.001",
    ("output", "columns"): "t,phi,phidot,theta,thetadot,tau_u,tau_f,mode,energy",
    ("output", "precision"): "17",
    ("output", "events"): "false",
}

IGNORED = {("solver", "method"), ("solver", "max_steps"),
           ("solver", "max_events")}

COLUMNS = ("t", "phi", "phidot", "theta", "thetadot", "tau_u", "tau_f",
           "mode", "energy", "p_phi")


class ScenarioError(Exception):
    pass


def strip_comment(value):
    """`#` or `;` after a blank starts a comment (README, Scenario files)."""
    for i, ch in enumerate(value):
        if ch in "#;" and (i == 0 or value[i - 1] in " \t"):
            return value[:i]
    return value


def read_ini(path):
    keys = {}
    section = None
    text = sys.stdin.read() if path == "-" else open(path, encoding="utf-8").read()
    for n, line in enumerate(text.splitlines(), 1):
        line = line.strip()
        if not line or line[0] in "#;":
            continue
        if line.startswith("["):
            if not line.endswith("]"):
                raise ScenarioError(f"{path}:{n}: bad section header")
            section = line[1:-1].strip()
            continue
        if "=" not in line or section is None:
            raise ScenarioError(f"{path}:{n}: expected key = value")
        key, value = line.split("=", 1)
        keys[(section, key.strip())] = strip_comment(value).strip()
    return keys


def apply_sets(keys, sets):
    for s in sets:
        name, sep, value = s.partition("=")
        section, dot, key = name.partition(".")
        if not sep or not dot:
            raise ScenarioError(f"--set {s}: expected SECTION.KEY=VALUE")
        keys[(section.strip(), key.strip())] = value.strip()


class Scenario:
    def __init__(self, keys):
        self.keys = dict(DEFAULTS)
        self.keys.update(keys)
        self.used = set(DEFAULTS)
        self._params()
        self._friction()
        self._input()
        y = [self.num("initial", k) for k in ("phi", "phidot", "theta", "thetadot")]
        self.y0 = y
        self.t_end = self.num("solver", "t_end")
        self.rtol = self.num("solver", "rtol")
        self.atol = self.num("solver", "atol")
        self.max_step = self.num("solver", "max_step")
        self.dt = self.num("output", "dt")
        self.precision = int(self.get("output", "precision"))
        self.columns = [c.strip() for c in self.get("output", "columns").split(",")]
        for c in self.columns:
            if c not in COLUMNS:
                raise ScenarioError(f"[output] columns: unknown column {c}")
        if self.get("output", "events") != "false":
            raise ScenarioError("[output] events = true is not supported here")
        if not (self.t_end > 0 and self.dt > 0):
            raise ScenarioError("t_end and dt must be > 0")
        unknown = [k for k in self.keys if k not in self.used and k not in IGNORED]
        if unknown:
            raise ScenarioError("unsupported keys: " + ", ".join(
                f"[{s}] {k}" for s, k in sorted(unknown)))

    def get(self, section, key):
        if (section, key) not in self.keys:
            raise ScenarioError(f"[{section}] {key} is required")
        self.used.add((section, key))
        return self.keys[(section, key)]

    def num(self, section, key):
        v = float(self.get(section, key))
        if not math.isfinite(v):
            raise ScenarioError(f"[{section}] {key} must be finite")
        return v

    def _params(self):
        k = self.keys
        if ("model", "alpha") in k:
            self.alpha, self.beta, self.gamma, self.delta = (
                self.num("model", n) for n in ("alpha", "beta", "gamma", "delta"))
        else:
            m_p, l_p, m_a, l_a, M, J, g = (
                self.num("model", n) for n in ("m_p", "l_p", "m_a", "l_a", "M", "J", "g"))
            # eq. (17)
            self.alpha = J + (M + m_a / 3.0 + m_p) * l_a * l_a
            self.beta = (M + m_p / 3.0) * l_p * l_p
            self.gamma = (M + m_p / 2.0) * l_a * l_p
            self.delta = (M + m_p / 2.0) * g * l_p
        self.b_theta = self.num("model", "b_theta")

    def _friction(self):
        self.friction = self.get("friction", "model")
        self.tau_c = self.tau_s = 0.0
        self.tau_v = self.num("friction", "tau_v")
        if self.friction in ("coulomb", "stiction"):
            self.tau_c = self.num("friction", "tau_c")
            # coulomb breaks away at tau_c
            self.tau_s = (self.num("friction", "tau_s")
                          if self.friction == "stiction" else self.tau_c)
        elif self.friction not in ("none", "viscous"):
            raise ScenarioError(f"[friction] model = {self.friction} is not supported here")

    def _input(self):
        kind = self.get("input", "type")
        if kind == "none":
            self.tau_u = 0.0
        elif kind == "constant":
            self.tau_u = self.num("input", "value")
        else:
            raise ScenarioError(f"[input] type = {kind} is not supported here")


# ------------------------------------------------------------------- model

FORWARD, BACKWARD, STUCK, SMOOTH = 1, -1, 0, 2


class Model:
    def __init__(self, sc):
        self.sc = sc
        self.a, self.b, self.g, self.d = sc.alpha, sc.beta, sc.gamma, sc.delta

    def friction(self, mode, y):
        """tau_F in mode `mode` at state y (while stuck: tau_stick)."""
        sc = self.sc
        if mode == STUCK:
            return self.tau_stick(y[2], y[3])
        if mode == SMOOTH:
            return sc.tau_v * y[1]
        return mode * sc.tau_c + sc.tau_v * y[1]   # eq. (42), per direction

    def stuck_thetaddot(self, theta, thetadot):
        return (self.d * math.sin(theta) - self.sc.b_theta * thetadot) / self.b

    def tau_stick(self, theta, thetadot):
        """The constraint torque that holds the arm (MODEL.md): first row of
        (18) with phidot = phiddot = 0."""
        thdd = self.stuck_thetaddot(theta, thetadot)
        return (self.sc.tau_u - self.g * math.cos(theta) * thdd
                + self.g * math.sin(theta) * thetadot * thetadot)

    def rhs_factory(self, mode):
        a, b, g, d = self.a, self.b, self.g, self.d
        sc = self.sc
        tau_u, b_theta, tau_v = sc.tau_u, sc.b_theta, sc.tau_v
        sin, cos = math.sin, math.cos
        if mode == STUCK:
            def rhs_stuck(t, y):
                th, thd = y[2], y[3]
                return [0.0, 0.0, thd, (d * sin(th) - b_theta * thd) / b]
            return rhs_stuck
        coulomb = 0.0 if mode == SMOOTH else mode * sc.tau_c

        def rhs(t, y):
            phd, th, thd = y[1], y[2], y[3]
            s, c = sin(th), cos(th)
            # D qddot = tau - C qdot - G, eq. (19), tau = tau_u - tau_F (23)
            r1 = (tau_u - coulomb - tau_v * phd
                  - (b * c * s * thd * phd + (b * c * s * phd - g * s * thd) * thd))
            r2 = -b_theta * thd + b * c * s * phd * phd + d * s
            d11 = a + b * s * s
            d12 = g * c
            det = d11 * b - d12 * d12
            return [phd, (b * r1 - d12 * r2) / det, thd, (d11 * r2 - d12 * r1) / det]
        return rhs

    def events_of(self, mode):
        """Terminal events of `mode`, each with the mode it leads to (None:
        decided at the event)."""
        if mode in (FORWARD, BACKWARD):
            def stop(t, y):
                return y[1]
            stop.terminal = True
            stop.direction = -mode   # forward: phidot falls to 0
            return [stop]
        if mode == STUCK:
            lim = self.sc.tau_s

            def up(t, y):
                return self.tau_stick(y[2], y[3]) - lim
            up.terminal = True
            up.direction = 1

            def down(t, y):
                return self.tau_stick(y[2], y[3]) + lim
            down.terminal = True
            down.direction = -1
            return [up, down]
        return []

    def initial_mode(self, y):
        if self.sc.friction in ("none", "viscous"):
            return SMOOTH
        if y[1] > 0:
            return FORWARD
        if y[1] < 0:
            return BACKWARD
        ts = self.tau_stick(y[2], y[3])
        if abs(ts) < self.sc.tau_s:   # strictly: at the threshold it breaks away
            return STUCK
        return FORWARD if ts > 0 else BACKWARD

    def switch(self, mode, which, y):
        """The mode after event `which` of `mode` fired at y (y may be
        adjusted: phidot = 0 exactly at a stop). Returns (mode, cause)."""
        if mode == STUCK:
            return (FORWARD if which == 0 else BACKWARD), "breakaway"
        y[1] = 0.0
        ts = self.tau_stick(y[2], y[3])
        if abs(ts) <= self.sc.tau_s:
            return STUCK, "stick"
        nxt = FORWARD if ts > 0 else BACKWARD
        return nxt, ("reversal" if nxt != mode else None)

    def energy(self, phd, th, thd):
        s, c = np.sin(th), np.cos(th)
        return 0.5 * ((self.a + self.b * s * s) * phd * phd
                      + 2.0 * self.g * c * phd * thd + self.b * thd * thd) + self.d * c

    def p_phi(self, phd, th, thd):
        s, c = np.sin(th), np.cos(th)
        return (self.a + self.b * s * s) * phd + self.g * c * thd


def mode_code(mode, phidot):
    if mode == SMOOTH:
        return (phidot > 0) - (phidot < 0)
    return mode


# ------------------------------------------------------------------ output

def output_times(t_end, dt):
    """Rows at k*dt (computed as k*dt) up to t_end, and t_end itself when it
    is not on that grid (a grid point a rounding error short counts).
    Returns the row times and where the integration stops."""
    n = int(math.floor(t_end / dt * (1.0 + 1e-12)))
    times = np.arange(n + 1, dtype=float) * dt
    last = float(times[-1])
    if last < t_end * (1.0 - 1e-12):
        return np.append(times, t_end), t_end
    return times, max(last, t_end)


class Writer:
    def __init__(self, sc, model, out):
        self.sc, self.model, self.out = sc, model, out
        p = sc.precision
        self.fmt = ",".join("%d" if c == "mode" else f"%.{p}g"
                            for c in sc.columns) + "\n"
        out.write(",".join(sc.columns) + "\n")
        self.rows = 0

    def rows_in_mode(self, mode, ts, ys):
        """Rows at times ts (array) with states ys (4 x n) in `mode`."""
        if len(ts) == 0:
            return
        m, sc = self.model, self.sc
        phi, phd, th, thd = ys
        cols = {"t": ts, "phi": phi, "phidot": phd, "theta": th, "thetadot": thd}
        n = len(ts)
        if "tau_u" in sc.columns:
            cols["tau_u"] = np.full(n, sc.tau_u)
        if "tau_f" in sc.columns:
            cols["tau_f"] = [m.friction(mode, (phi[i], phd[i], th[i], thd[i]))
                             for i in range(n)]
        if "mode" in sc.columns:
            cols["mode"] = [mode_code(mode, v) for v in phd.tolist()]
        if "energy" in sc.columns:
            cols["energy"] = m.energy(phd, th, thd)
        if "p_phi" in sc.columns:
            cols["p_phi"] = m.p_phi(phd, th, thd)
        lists = [cols[c].tolist() if isinstance(cols[c], np.ndarray) else cols[c]
                 for c in sc.columns]
        fmt = self.fmt
        self.out.write("".join(fmt % row for row in zip(*lists)))
        self.rows += n


# -------------------------------------------------------------------- run

def simulate(sc, out, events_out):
    model = Model(sc)
    times, t_stop = output_times(sc.t_end, sc.dt)
    writer = Writer(sc, model, out)
    y = list(map(float, sc.y0))
    t = 0.0
    mode = model.initial_mode(y)
    nxt = 0                  # index of the next row to write
    nfev = nevents = segments = 0
    opts = {"rtol": sc.rtol, "atol": sc.atol}
    if sc.max_step > 0:
        opts["max_step"] = sc.max_step
    while True:
        segments += 1
        evs = model.events_of(mode)
        sol = solve_ivp(model.rhs_factory(mode), (t, t_stop), y, method="DOP853",
                        t_eval=times[nxt:], events=evs or None, **opts)
        nfev += sol.nfev
        if sol.status < 0:
            print(f"scipy_furuta: t = {t:.17g}: solve_ivp failed: {sol.message}",
                  file=sys.stderr)
            return 3, (nfev, nevents, segments, writer.rows)
        # solve_ivp leaves t and y as empty lists when no t_eval point fell
        # inside the segment
        st = np.asarray(sol.t, dtype=float)
        sy = np.asarray(sol.y, dtype=float).reshape(4, len(st))
        which, t_ev = None, t_stop
        if sol.status == 1:
            for i, te in enumerate(sol.t_events):
                if len(te) and (which is None or te[0] < t_ev):
                    which, t_ev = i, float(te[0])
        if which is None:    # reached t_stop: every remaining row is in sol
            writer.rows_in_mode(mode, st, sy)
            nxt += len(st)
            break
        keep = st < t_ev  # rows at the event instant come after the switch
        writer.rows_in_mode(mode, st[keep], sy[:, keep])
        nxt += int(np.count_nonzero(keep))
        y = [float(v) for v in sol.y_events[which][0]]
        t = t_ev
        frm = mode_code(mode, y[1])
        new, cause = model.switch(mode, which, y)
        mode = new
        if cause is not None:
            nevents += 1
            if events_out is not None:
                events_out.write("%.17g,%d,%d,%s\n"
                                 % (t, frm, mode_code(mode, y[1]), cause))
        at = nxt
        while at < len(times) and times[at] <= t:
            at += 1
        if at > nxt:
            n = at - nxt
            writer.rows_in_mode(mode, times[nxt:at],
                                np.array([[v] * n for v in y]))
            nxt = at
        if t >= t_stop:
            break
    return 0, (nfev, nevents, segments, writer.rows)


def main(argv):
    sets, events_path, stats, scenario = [], None, False, None
    i = 1
    while i < len(argv):
        a = argv[i]
        if a in ("--set", "--events") and i + 1 < len(argv):
            if a == "--set":
                sets.append(argv[i + 1])
            else:
                events_path = argv[i + 1]
            i += 2
            continue
        if a == "--stats":
            stats = True
        elif a in ("-h", "--help"):
            print(__doc__)
            return 0
        elif scenario is None and (a == "-" or not a.startswith("-")):
            scenario = a
        else:
            print(f"scipy_furuta: bad argument {a}", file=sys.stderr)
            return 2
        i += 1
    if scenario is None:
        print("scipy_furuta: no scenario given", file=sys.stderr)
        return 2
    try:
        keys = read_ini(scenario)
        apply_sets(keys, sets)
        sc = Scenario(keys)
    except (ScenarioError, OSError, ValueError) as e:
        print(f"scipy_furuta: {e}", file=sys.stderr)
        return 2
    events_out = None
    if events_path:
        events_out = open(events_path, "w")
        events_out.write("t,from_mode,to_mode,cause\n")
    out = sys.stdout
    status, (nfev, nevents, segments, rows) = simulate(sc, out, events_out)
    out.flush()
    if events_out:
        events_out.close()
    if stats:
        print(f"rhs_evals = {nfev}\nevents = {nevents}\nsegments = {segments}\n"
              f"rows = {rows}", file=sys.stderr)
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv))
