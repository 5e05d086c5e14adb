#!/usr/bin/env python3
"""A process controller for furuta-sim ([input] type = process): the
balancing law of the built-in sampled feedback, u = -L (x - x0) saturated
at +-limit, computed as src/control.c computes it, so that
lund-balance-process.ini gives the trajectory of lund-balance-sampled.ini.

The line protocol (furuta-sim-scenario(5), "Controllers in a process"):
furuta-sim writes one line per sampling instant, "t phi phidot theta
thetadot", and reads one line back holding u; the [controller] keys arrive
as environment variables FURUTA_CONTROLLER_<key> (here gains, limit,
about), the period as FURUTA_PERIOD, the protocol version as
FURUTA_PROTOCOL. Standard library only."""
import math
import os
import sys


def main():
    if os.environ.get('FURUTA_PROTOCOL') != '1':
        sys.exit('lund_balance.py: speaks furuta-sim protocol 1, got '
                 + repr(os.environ.get('FURUTA_PROTOCOL')))
    env = os.environ
    gains = [float(g) for g in env['FURUTA_CONTROLLER_gains'].split(',')]
    if len(gains) != 4:
        sys.exit('lund_balance.py: [controller] gains: expected 4 numbers')
    limit = float(env.get('FURUTA_CONTROLLER_limit', '0'))
    about = env.get('FURUTA_CONTROLLER_about', 'upright')
    theta0 = math.pi if about == 'hanging' else 0.0
    l_phi, l_phidot, l_theta, l_thetadot = gains
    for line in sys.stdin:
        t, phi, phidot, theta, thetadot = map(float, line.split())
        # the theta error wrapped to (-pi, pi], as control.c's nearest_wrap
        wrap = math.ceil((theta - theta0 - math.pi) / (2.0 * math.pi))
        err = theta - theta0 - 2.0 * math.pi * wrap
        u = -(l_phi * phi + l_phidot * phidot + l_theta * err
              + l_thetadot * thetadot)
        if limit > 0:
            u = max(-limit, min(u, limit))
        # repr: the shortest text that reads back as the same double
        sys.stdout.write(repr(u) + '\n')
        sys.stdout.flush()


if __name__ == '__main__':
    main()
