#!/usr/bin/env python3
"""Test vectors for the general rigid-body model (beta_s != beta).

    tests/unit/gen_eq24_general.py > tests/unit/data/eq24_general.csv
    tests/unit/gen_eq24_general.py --check tests/unit/data/eq24_general.csv

Independent of src/: everything comes from the Lagrangian of the mass
matrix D = [alpha + beta_s s^2, gamma c; gamma c, beta], potential
delta cos(theta) (s = sin(theta), c = cos(theta), theta from upright).

1. Symbolically (sympy): the equations of motion by Euler-Lagrange; that
   the closed forms written in src/model.c's comment (transcribed below) are
   exactly D^-1 (tau - C qdot - G); that the rigid-body kinetic energy of a
   body with principal moments J_px, J_py, J_pz on an arm (3-D kinematics,
   rotation matrices) is that Lagrangian's with alpha = J_arm + m l_a^2 +
   J_pz, beta = J_px + m l_cm^2, beta_s = J_py + m l_cm^2 - J_pz,
   gamma = m l_a l_cm, delta = m g l_cm; that the spinning equilibrium
   solves cos(theta0) = -delta / (beta_s phidot0^2); and that Quanser's
   workbook equations of the QUBE-Servo 2 (pendulum angle from hanging) are
   the general model's with the lumped values and the angle mapping that
   scenarios/qube-servo2-quanser.ini gives.
2. Numerically (mpmath, 40 digits): at random parameter sets with
   beta_s != beta (rigid bodies, and lumped sets with beta_s of either sign
   and zero) and random states, phiddot and thetaddot by solving
   D qddot = tau - (C qdot + G) (the Euler-Lagrange terms), the energy E,
   the arm momentum p_phi = dL/dphidot, the holding torque hold (the tau_phi
   that gives phiddot = 0 at this state), the stuck arm's thetaddot
   (phidot = phiddot = 0) and the stick torque tau_phi - hold(phidot = 0).

Inputs are doubles in shortest round-trip form; outputs have 25 significant
digits, so that strtod rounds them correctly. --check does part 1, then
regenerates part 2 and compares it with FILE byte for byte (a fixed seed of
Python's Mersenne Twister, stable across versions)."""

import random
import sys

try:
    import mpmath
    import sympy as sp
except ImportError as e:   # the test skips (tools/test installs them)
    print(f"SKIP: {e} (Debian python3-sympy, python3-mpmath)", file=sys.stderr)
    sys.exit(77)

mpmath.mp.dps = 40
SEED = 20261217
ROWS = 48

al, be, bs, ga, de = sp.symbols("alpha beta beta_s gamma delta", real=True)
t = sp.symbols("t", real=True)
phi = sp.Function("phi")(t)
th = sp.Function("theta")(t)
w, v, wd, vd, tq, tf, thv = sp.symbols(
    "phidot thetadot phiddot thetaddot tau_phi tau_theta th", real=True)


def lagrangian():
    s, c = sp.sin(th), sp.cos(th)
    T = sp.Rational(1, 2) * ((al + bs * s**2) * phi.diff(t)**2
                             + 2 * ga * c * phi.diff(t) * th.diff(t)
                             + be * th.diff(t)**2)
    V = de * c
    return T, V


def plain(e):
    """Time functions -> plain symbols."""
    e = e.subs({phi.diff(t, 2): wd, th.diff(t, 2): vd})
    e = e.subs({phi.diff(t): w, th.diff(t): v})
    return e.subs({th: thv})


def equations():
    """Euler-Lagrange residuals R_i = d/dt dL/dqdot_i - dL/dq_i - tau_i."""
    T, V = lagrangian()
    L = T - V
    res = []
    for q, tau in ((phi, tq), (th, tf)):
        r = sp.diff(L.diff(q.diff(t)), t) - L.diff(q) - tau
        res.append(sp.expand(plain(r)))
    return res, plain(T + V), plain(L.diff(phi.diff(t)))


def symbolic_checks():
    res, energy, p_phi = equations()
    # mass matrix and the rest (C qdot + G - tau) from the residuals
    D = sp.Matrix([[res[i].coeff(x) for x in (wd, vd)] for i in range(2)])
    n = sp.Matrix([res[i].subs({wd: 0, vd: 0}) for i in range(2)])
    s, c = sp.sin(thv), sp.cos(thv)
    assert sp.simplify(D - sp.Matrix([[al + bs * s**2, ga * c],
                                      [ga * c, be]])) == sp.zeros(2, 2)
    qdd = D.LUsolve(-n)
    # src/model.c's closed forms (comment above fu_model_accel)
    I = al + bs * s**2
    den = al * be - ga**2 + (be * bs + ga**2) * s**2
    f1 = (bs * ga * (s**2 - 1) * s * w**2 - 2 * be * bs * c * s * w * v
          + be * ga * s * v**2 - ga * de * c * s + be * tq - ga * c * tf) / den
    f2 = (bs * I * c * s * w**2 + 2 * bs * ga * (1 - s**2) * s * w * v
          - ga**2 * c * s * v**2 + de * I * s - ga * c * tq + I * tf) / den
    assert sp.simplify(qdd[0] - f1) == 0, "phiddot"
    assert sp.simplify(qdd[1] - f2) == 0, "thetaddot"
    assert sp.simplify(sp.expand(D.det()) - sp.expand(den)) == 0, "det D"
    # Gaefvert's eq. (24) is the case beta_s = beta
    g1 = (be * ga * (s**2 - 1) * s * w**2 - 2 * be**2 * c * s * w * v
          + be * ga * s * v**2 - ga * de * c * s + be * tq - ga * c * tf)
    assert sp.simplify((f1 * den - g1).subs(bs, be)) == 0, "eq. (24)"
    # equilibria: at phiddot = thetaddot = thetadot = 0 and no torque the
    # second residual is -s (beta_s c w^2 + delta) (eq. 25), zero at the
    # spinning equilibrium cos(theta0) = -delta / (beta_s w^2) (eq. 26)
    r2 = res[1].subs({wd: 0, vd: 0, v: 0, tq: 0, tf: 0})
    assert sp.simplify(r2 - (-s * (bs * c * w**2 + de))) == 0, "eq. (25)"
    # energy and momentum
    assert sp.simplify(energy - (sp.Rational(1, 2) * (I * w**2 + 2 * ga * c * w
                                                      * v + be * v**2)
                                 + de * c)) == 0
    assert sp.simplify(p_phi - (I * w + ga * c * v)) == 0
    rigid_body_check()
    quanser_check(res)
    print("symbolic checks passed", file=sys.stderr)


def quanser_check(res):
    """scenarios/qube-servo2-quanser.ini: Quanser's workbook equations, in
    its angles (alpha_Q = 0 hanging, theta_Q the arm), are the general
    model's with phi = theta_Q, theta = alpha_Q + pi and the lumped values
    written in that file's comments."""
    m_r, L_r, m_p, L_p, g = sp.symbols("m_r L_r m_p L_p g", positive=True)
    a, ad, add = sp.symbols("alpha_Q alphadot_Q alphaddot_Q", real=True)
    J_r = m_r * L_r**2 / 12
    J_p = m_p * L_p**2 / 12
    lump = {al: J_r + m_p * L_r**2, be: J_p + m_p * L_p**2 / 4,
            bs: m_p * L_p**2 / 4, ga: m_p * L_p * L_r / 2,
            de: m_p * g * L_p / 2}
    to_q = {thv: a + sp.pi, v: ad, vd: add}
    ours = [sp.simplify(r.subs(lump).subs(to_q)) for r in res]
    ca, sa = sp.cos(a), sp.sin(a)
    q1 = ((m_p * L_r**2 + m_p * L_p**2 / 4 - m_p * L_p**2 / 4 * ca**2 + J_r) * wd
          - (m_p * L_p * L_r / 2) * ca * add
          + (m_p * L_p**2 / 2) * sa * ca * w * ad
          + (m_p * L_p * L_r / 2) * sa * ad**2 - tq)
    q2 = (-(m_p * L_p * L_r / 2) * ca * wd + (J_p + m_p * L_p**2 / 4) * add
          - (m_p * L_p**2 / 4) * ca * sa * w**2
          + (m_p * g * L_p / 2) * sa - tf)
    assert sp.simplify(ours[0] - q1) == 0, ("Quanser row 1", ours[0] - q1)
    assert sp.simplify(ours[1] - q2) == 0, ("Quanser row 2", ours[1] - q2)


def rigid_body_check():
    """T of a rigid body on the arm (3-D kinematics) is the Lagrangian's."""
    J_arm, l_a, m, l_cm, Jx, Jy, Jz, g = sp.symbols(
        "J_arm l_a m_p l_cm J_px J_py J_pz g", positive=True)
    p, q = sp.symbols("phi theta", real=True)
    # world frame: z up. The arm along its x axis after rotating by phi
    # about z; the pendulum turns about that x axis by theta from upright.
    Rz = sp.Matrix([[sp.cos(p), -sp.sin(p), 0], [sp.sin(p), sp.cos(p), 0],
                    [0, 0, 1]])
    Rx = sp.Matrix([[1, 0, 0], [0, sp.cos(q), -sp.sin(q)],
                    [0, sp.sin(q), sp.cos(q)]])
    R = Rz * Rx                       # body axes (x joint, y, z long axis)
    pos = Rz * sp.Matrix([l_a, 0, 0]) + R * sp.Matrix([0, 0, l_cm])
    # angular velocity in body axes: omega^ = R^T dR/dt
    dR = R.diff(p) * w + R.diff(q) * v
    W = sp.simplify(R.T * dR)
    omega = sp.Matrix([W[2, 1], W[0, 2], W[1, 0]])
    vel = pos.diff(p) * w + pos.diff(q) * v
    T = (sp.Rational(1, 2) * J_arm * w**2
         + sp.Rational(1, 2) * m * (vel.T * vel)[0]
         + sp.Rational(1, 2) * (Jx * omega[0]**2 + Jy * omega[1]**2
                                + Jz * omega[2]**2))
    V = m * g * pos[2]
    s, c = sp.sin(q), sp.cos(q)
    lump = {al: J_arm + m * l_a**2 + Jz, be: Jx + m * l_cm**2,
            bs: Jy + m * l_cm**2 - Jz, ga: m * l_a * l_cm, de: m * g * l_cm}
    T0 = sp.Rational(1, 2) * ((al + bs * s**2) * w**2 + 2 * ga * c * w * v
                              + be * v**2)
    # the sign of gamma depends on which way theta turns: theta positive
    # tips the pendulum towards -y here, i.e. against the arm's motion for
    # phi positive; flip theta's direction to match the convention of
    # Gaefvert's Figure (gamma > 0)
    diffT = sp.simplify(sp.expand_trig(T.subs({q: -q, v: -v})
                                       - T0.subs(lump).subs(q, q)))
    assert diffT == 0, ("rigid-body T", diffT)
    assert sp.simplify(V.subs(q, -q) - (de * c).subs(lump)) == 0


def rows():
    rng = random.Random(SEED)
    out = []
    for i in range(ROWS):
        kind = i % 4
        if kind == 0:
            # a rigid body of bench scale, its principal moments within the
            # triangle inequalities (|J_px - J_pz| <= J_py <= J_px + J_pz)
            m = rng.uniform(0.01, 0.3)
            l_cm = rng.uniform(0.03, 0.3)
            l_a = rng.uniform(0.05, 0.4)
            J_arm = rng.uniform(0.0, 1e-3)
            Jx = m * l_cm**2 * rng.uniform(0.05, 0.5)
            Jz = Jx * rng.uniform(0.0, 0.5)
            Jy = Jx + Jz * rng.uniform(-1.0, 1.0)
            a = J_arm + m * l_a**2 + Jz
            b = Jx + m * l_cm**2
            b_s = Jy + m * l_cm**2 - Jz
            g = m * l_a * l_cm
            d = m * 9.81 * l_cm
        else:
            scale = 10.0 ** rng.uniform(-3.0, 1.0)
            a = scale * rng.uniform(0.2, 3.0)
            b = scale * rng.uniform(0.2, 3.0)
            g = rng.uniform(-0.99, 0.99) * (a * b) ** 0.5
            d = scale * rng.uniform(0.1, 30.0)
            if kind == 1:
                b_s = 0.75 * b                       # Quanser's workbook
            elif kind == 2:
                b_s = rng.uniform(-0.95, 0.0) * a    # negative, a lumped set
            else:
                b_s = b * rng.uniform(0.0, 3.0) if i % 8 else 0.0
        phidot = rng.uniform(-10.0, 10.0)
        theta = rng.uniform(-7.0, 7.0)
        if i % 12 == 5:
            theta = 0.0
        if i % 12 == 9:
            theta = 1.5707963267948966
        thetadot = rng.uniform(-10.0, 10.0)
        tau_phi = 10.0 * d * rng.uniform(-1.0, 1.0)
        tau_theta = 10.0 * d * rng.uniform(-1.0, 1.0)
        out.append((a, b, b_s, g, d, phidot, theta, thetadot, tau_phi,
                    tau_theta))
    return out


def evaluate(row):
    a, b, b_s, g, d, w0, th0, v0, tp, tt = (mpmath.mpf(x) for x in row)
    s, c = mpmath.sin(th0), mpmath.cos(th0)
    # the Euler-Lagrange terms, evaluated from the symbolic residuals
    res, energy, p_phi = EQS
    sub = {al: a, be: b, bs: b_s, ga: g, de: d, w: w0, v: v0, thv: th0,
           tq: tp, tf: tt}

    def ev(e, extra=None):
        vals = dict(sub)
        if extra:
            vals.update(extra)
        f = sp.lambdify(list(vals.keys()), e, "mpmath")
        return f(*vals.values())

    D = mpmath.matrix([[a + b_s * s**2, g * c], [g * c, b]])
    n = [ev(res[i], {wd: 0, vd: 0}) for i in range(2)]   # C qdot + G - tau
    qdd = mpmath.lu_solve(D, mpmath.matrix([-n[0], -n[1]]))
    E = ev(energy)
    P = ev(p_phi)
    # holding torque: phiddot = 0, thetaddot from row 2, tau_phi from row 1
    n0 = [ev(res[i], {wd: 0, vd: 0, tq: 0}) for i in range(2)]
    vd_h = -n0[1] / b
    hold = g * c * vd_h + n0[0]
    # the stuck arm: phidot = phiddot = 0
    n1 = [ev(res[i], {wd: 0, vd: 0, tq: 0, w: 0}) for i in range(2)]
    vd_s = -n1[1] / b
    stick = tp - (g * c * vd_s + n1[0])
    return [qdd[0], qdd[1], E, P, hold, vd_s, stick]


HEADER = """# Test vectors for the general rigid-body model, D11 = alpha + beta_s sin^2(theta)
# (beta_s != beta), made by tests/unit/gen_eq24_general.py from the Lagrangian with
# sympy and 40-digit mpmath, independently of src/. Inputs are doubles (shortest
# round-trip form); outputs have 25 significant digits. hold: the tau_phi giving
# phiddot = 0 at this state; stuck_thetaddot: thetaddot with phidot = phiddot = 0;
# stick: tau_phi - hold at phidot = 0 (the arm's constraint torque, tau_u = tau_phi).
alpha,beta,beta_s,gamma,delta,phidot,theta,thetadot,tau_phi,tau_theta,phiddot,thetaddot,E,p_phi,hold,stuck_thetaddot,stick
"""


def document():
    lines = [HEADER]
    for row in rows():
        vals = [repr(float(x)) for x in row]
        vals += [mpmath.nstr(x, 25, min_fixed=0, max_fixed=0)
                 for x in evaluate(row)]
        lines.append(",".join(vals) + "\n")
    return "".join(lines)


EQS = None


def main(argv):
    global EQS
    EQS = equations()
    if len(argv) == 3 and argv[1] == "--check":
        symbolic_checks()
        with open(argv[2]) as f:
            stored = f.read()
        if stored != document():
            print(f"{argv[2]}: differs from what the generator makes",
                  file=sys.stderr)
            return 1
        print(f"{argv[2]}: reproduced", file=sys.stderr)
        return 0
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    sys.stdout.write(document())
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
