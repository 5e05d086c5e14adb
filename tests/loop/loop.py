#!/usr/bin/env python3
"""Test 'loop': measurements in the loop, end to end through the binary.

A sampled feedback law (tests/loop/loop.ini: period T = 2^-8 s, rows every
T/4, explicit gains) is run with what a real controller sees, and the torque
it applied (the tau_u column) is checked against an independent computation
from the same run's rows: at every sampling instant t_k = k T the row holds
the exact state y_k, and the law u_k = -L (m_k - x0) is computed here, in
Python, from m_k, the state as the sensor model of furuta-sim-scenario(5)
says the controller reads it (quantised angles, backward differences or the
discretised filters), through the amplifier (resolution, dead zone, limit),
applied n samples later or at k T + delay. Checked:

- quantised angles: tau_u is piecewise constant on the sampling grid,
  differs from the exact run's, and equals the law on the quantised rows;
- a delay of n samples shifts the applied torque by exactly n periods (0
  before the first arrives); a delay of 2.5 periods makes tau_u change at
  k T + 2.5 T and nowhere else;
- velocity = difference, tustin, backward_euler: the recursions on the
  (quantised) angles;
- the amplifier against its definition;
- noise: with [output] and [sensor] measuring alike and dt = T, the rows'
  angles are exactly what the controller read, and the rows' seed does not
  change the torque.

Usage: loop.py FURUTA_SIM LOOP_INI
"""
import math
import subprocess
import sys

T = 0.00390625
PER = 4                       # rows per sampling period (dt = T / 4)
L = (-0.16684794316570378, -0.083754726184498821, -1.0557318400857949,
     -0.19258987096160968)
LIMIT = 0.1
TWO_PI = 2.0 * math.pi
TOL = 1e-13                   # N m; the same arithmetic: expect 0

failures = []
worst = [0.0]


def bad(msg):
    failures.append(msg)


def run(exe, base, *sets):
    args = [exe]
    for s in sets:
        args += ['--set', s]
    r = subprocess.run(args + [base], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f'loop.py: furuta-sim {" ".join(sets)} failed '
                 f'({r.returncode}): {r.stderr.strip()}')
    lines = r.stdout.splitlines()
    head = lines[0].split(',')
    return [dict(zip(head, map(float, ln.split(',')))) for ln in lines[1:]]


def quantise(x, step):
    return round(x / step) * step


def law(m):
    """eq. (36) about upright, the theta error wrapped as control.c does."""
    phi, phidot, theta, thetadot = m
    wrap = math.ceil((theta - math.pi) / TWO_PI)
    err = theta - TWO_PI * wrap
    return -(L[0] * phi + L[1] * phidot + L[2] * err + L[3] * thetadot)


def amplify(u, resolution=0.0, dead_zone=0.0):
    if resolution > 0:
        u = quantise(u, resolution) + 0.0
    if dead_zone > 0:
        u = 0.0 if abs(u) <= dead_zone else u - math.copysign(dead_zone, u)
    return max(-LIMIT, min(u, LIMIT))


class Sensor:
    """furuta-sim-scenario(5), Measurements in the loop, written afresh."""

    def __init__(self, counts=0, velocity='exact', w=50.0):
        self.step = TWO_PI / counts if counts else 0.0
        self.velocity = velocity
        if velocity == 'tustin':
            self.a, self.b = (2 - w * T) / (2 + w * T), 2 * w / (2 + w * T)
        elif velocity == 'backward_euler':
            self.a, self.b = 1 / (1 + w * T), w / (1 + w * T)
        self.q = self.v = None

    def read(self, row):
        q = [row['phi'], row['theta']]
        if self.step:
            q = [quantise(x, self.step) for x in q]
        v = [row['phidot'], row['thetadot']]
        if self.velocity != 'exact':
            dq = [0.0, 0.0] if self.q is None else \
                [q[i] - self.q[i] for i in range(2)]
            if self.velocity == 'difference':
                v = [d / T for d in dq]
            else:
                vl = self.v or [0.0, 0.0]
                v = [self.a * vl[i] + self.b * dq[i] for i in range(2)]
            self.q, self.v = q, v
        return (q[0], v[0], q[1], v[1])


def samples(rows, per=PER):
    """The rows at the sampling instants before t_end (the run ends at
    t_end: a sample there would act only after it)."""
    out = rows[:-1:per]
    for k, r in enumerate(out):
        if r['t'] != k * T:
            sys.exit(f'loop.py: row {k * per} at t = {r["t"]!r}, not {k * T!r}')
    return out


def close(label, got, want):
    e = abs(got - want)
    worst[0] = max(worst[0], e)
    if not e <= TOL:
        bad(f'{label}: tau_u = {got!r}, want {want!r} (error {e:.3g})')
        return False
    return True


def held_from(rows, label, starts):
    """tau_u is constant from each row index of `starts` to the next: the
    torque changes only there."""
    starts = sorted(starts)
    for a, b in zip(starts, starts[1:] + [len(rows)]):
        for i in range(a, b):
            if rows[i]['tau_u'] != rows[a]['tau_u']:
                bad(f'{label}: tau_u changes at t = {rows[i]["t"]} inside '
                    f'[{rows[a]["t"]}, {rows[b - 1]["t"]}]')
                return


def check_law(label, rows, sensor, delay_n=0, **amp):
    """tau_u at t_k is the amplified law of the measurement n samples
    earlier (0 before it), and holds until t_{k+1}."""
    u = [amplify(law(sensor.read(r)), **amp) for r in samples(rows)]
    for k, r in enumerate(samples(rows)):
        want = u[k - delay_n] if k >= delay_n else 0.0
        if not close(f'{label}, t = {r["t"]}', r['tau_u'], want):
            break
    held_from(rows, label, range(0, len(rows) - 1, PER))
    return u


def main():
    exe, base = sys.argv[1:3]
    exact = run(exe, base)
    check_law('exact', exact, Sensor())

    # quantised angles
    quant = run(exe, base, 'sensor.encoder_counts=1024')
    u_q = check_law('encoder_counts = 1024', quant, Sensor(1024))
    diff = max(abs(a['tau_u'] - b['tau_u']) for a, b in zip(quant, exact))
    if not diff > 1e-3:
        bad(f'quantised: tau_u within {diff:.3g} N m of the exact run\'s')
    seen = [law(Sensor().read(r)) for r in samples(quant)]
    differ = sum(1 for a, b in zip(u_q, seen) if a != amplify(b))
    if differ < len(u_q) // 2:
        bad(f'quantised: the law on exact and on quantised angles differ '
            f'at only {differ} of {len(u_q)} samples')
    print(f'loop: quantised angles (1024 counts): tau_u differs from the '
          f'exact run by up to {diff:.3g} N m; law of the quantised state '
          f'at {differ}/{len(u_q)} samples differs from the exact state\'s')

    # a delay of n samples: the same law, n periods later
    for n in (1, 3):
        rows = run(exe, base, f'input.delay={n * T!r}')
        check_law(f'delay = {n} periods', rows, Sensor(), delay_n=n)
    # 2.5 periods: u_j acts from (j + 2.5) T, rows land there exactly
    rows = run(exe, base, f'input.delay={2.5 * T!r}')
    u = [law(Sensor().read(r)) for r in samples(rows)]
    first = int(2.5 * PER)
    for i, r in enumerate(rows[:-1]):
        j = (i - first) // PER
        want = amplify(u[j]) if i >= first else 0.0
        if not close(f'delay = 2.5 periods, t = {r["t"]}', r['tau_u'],
                     want):
            break
    held_from(rows, 'delay = 2.5 periods',
              [0] + list(range(first, len(rows) - 1, PER)))

    # velocity estimators, on exact and on quantised angles
    for v in ('difference', 'tustin', 'backward_euler'):
        rows = run(exe, base, f'sensor.velocity={v}')
        check_law(f'velocity = {v}', rows, Sensor(0, v))
        rows = run(exe, base, f'sensor.velocity={v}',
                   'sensor.encoder_counts=2048')
        check_law(f'velocity = {v}, 2048 counts', rows, Sensor(2048, v))
    rows = run(exe, base, 'sensor.velocity=tustin', 'sensor.cutoff=200')
    check_law('velocity = tustin, cutoff = 200', rows,
              Sensor(0, 'tustin', 200.0))

    # the amplifier
    amp = dict(resolution=0.004, dead_zone=0.006)
    rows = run(exe, base, 'input.resolution=0.004', 'input.dead_zone=0.006')
    check_law('resolution, dead_zone', rows, Sensor(), **amp)
    both = run(exe, base, 'input.resolution=0.004', 'input.dead_zone=0.006',
               'sensor.encoder_counts=1024', f'input.delay={2 * T!r}')
    check_law('resolution, dead_zone, 1024 counts, delay 2', both,
              Sensor(1024), delay_n=2, **amp)

    # noise: the rows measure as the controller does, one row per sample
    meas = ['encoder_counts=2048', 'noise_std=0.002', 'seed=5']
    noisy = run(exe, base, f'output.dt={T!r}',
                *[f'{s}.{m}' for s in ('sensor', 'output') for m in meas])
    for k, r in enumerate(samples(noisy, 1)):
        m = (r['phi'], r['phidot'], r['theta'], r['thetadot'])
        if not close(f'noise, t = {r["t"]}', r['tau_u'], amplify(law(m))):
            break
    other = run(exe, base, f'output.dt={T!r}',
                *[f'{s}.{m}' for s in ('sensor', 'output') for m in meas],
                'output.seed=6')
    if [r['tau_u'] for r in other] != [r['tau_u'] for r in noisy]:
        bad('noise: the rows\' seed changed the torque')
    if [r['theta'] for r in other] == [r['theta'] for r in noisy]:
        bad('noise: the rows\' seed changed no angle')
    quiet = run(exe, base, f'output.dt={T!r}', 'sensor.encoder_counts=2048')
    if max(abs(a['tau_u'] - b['tau_u']) for a, b in zip(quiet, noisy)) < 1e-4:
        bad('noise: the sensor\'s noise does not change the torque')

    for f in failures:
        print('FAIL:', f, file=sys.stderr)
    if failures:
        return 1
    print(f'loop: every applied torque equals the independent computation '
          f'(largest difference {worst[0]:.3g} N m)')
    return 0


if __name__ == '__main__':
    sys.exit(main())
