"""tools/sweep's helpers (Python 3 standard library only).

    sweeplib.py expand [--samples N] [--seed S] KEY=SPEC...
        the runs, one a line: INDEX, NAME, then KEY=VALUE pairs, separated
        by tabs; the grid axes in the order given (the last varying
        fastest), then the random sample (fastest of all)
    sweeplib.py row OUTDIR INDEX STATUS
        OUTDIR/.sweep/rows/INDEX.json: what the summary says of run INDEX
    sweeplib.py summarize OUTDIR KEY...
        OUTDIR/summary.csv from the rows; prints the counts; exit 3 when a
        run failed or has no result

SPEC (see tools/sweep --help): comma-separated items, each a value, a
linear range A:B:N or a logarithmic range log:A:B:N; or, alone,
uniform(A,B) or normal(M,S), a random axis drawn --samples times.
Exit status 2 with a message for a bad SPEC.
"""

import csv
import json
import math
import os
import random
import re
import sys

NUMBER = r'[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?'
RANGE_LIKE = re.compile(r'^(?:log:|' + NUMBER + r':)')
RANDOM = re.compile(r'^(uniform|normal)\((.*)\)$')
# --stats lines that depend on the machine, not on the run
MACHINE_STATS = {'cpu_run_s', 'cpu_per_rhs_us', 'peak_rss_kib'}
UNSAFE = re.compile(r'[^A-Za-z0-9._=+-]')
STAT_LINE = re.compile(r'^([A-Za-z_][A-Za-z0-9_]*) = (.*)$')


class SpecError(Exception):
    pass


def fmt(x):
    """A value as --set reads it: integral values without a fraction
    (integer keys refuse 1000.0), others by the shortest round trip."""
    if x == 0:
        return '0'
    if x.is_integer() and abs(x) < 1e15:
        return str(int(x))
    return repr(x)


def number(text, what):
    if not re.fullmatch(NUMBER, text.strip()):
        raise SpecError(f"{what} '{text}' is not a number")
    value = float(text)
    if not math.isfinite(value):
        raise SpecError(f"{what} '{text}' is not finite")
    return value


def count(text, what):
    if not re.fullmatch(r'\d+', text.strip()) or int(text) < 2:
        raise SpecError(f"{what} '{text}': the number of values must be an integer of at least 2")
    return int(text)


def expand_range(item):
    parts = item.split(':')
    if parts[0] == 'log':
        if len(parts) != 4:
            raise SpecError(f"'{item}': a logarithmic range is log:A:B:N")
        a, b = number(parts[1], 'A'), number(parts[2], 'B')
        n = count(parts[3], 'N')
        if a <= 0 or b <= 0:
            raise SpecError(f"'{item}': a logarithmic range needs A > 0 and B > 0")
        # endpoints exact; between them equal steps of log10, so that
        # log:1e-3:1:4 gives 0.001, 0.01, 0.1, 1
        la, lb = math.log10(a), math.log10(b)
        return [a if i == 0 else b if i == n - 1 else
                10.0 ** ((la * (n - 1 - i) + lb * i) / (n - 1)) for i in range(n)]
    if len(parts) != 3:
        raise SpecError(f"'{item}': a linear range is A:B:N")
    a, b = number(parts[0], 'A'), number(parts[1], 'B')
    n = count(parts[2], 'N')
    # (a (n-1-i) + b i) / (n-1): exact endpoints, i/10 for 0:1:11
    return [(a * (n - 1 - i) + b * i) / (n - 1) for i in range(n)]


def parse_axis(spec):
    """('grid', [values]) or ('uniform'|'normal', (p1, p2))."""
    key, _, values = spec.partition('=')
    m = RANDOM.match(values)
    if m:
        args = m.group(2).split(',')
        if len(args) != 2:
            raise SpecError(f"{key}: {m.group(1)}() takes two numbers")
        p1, p2 = number(args[0], 'the first'), number(args[1], 'the second')
        if m.group(1) == 'uniform' and not p1 < p2:
            raise SpecError(f"{key}: uniform(A,B) needs A < B")
        if m.group(1) == 'normal' and not p2 > 0:
            raise SpecError(f"{key}: normal(M,S) needs S > 0")
        return key, m.group(1), (p1, p2)
    out = []
    for item in values.split(','):
        if RANGE_LIKE.match(item) and ':' in item:
            try:
                out.extend(fmt(v) for v in expand_range(item))
            except SpecError as e:
                raise SpecError(f'{key}: {e}') from None
        else:
            out.append(item)
    return key, 'grid', out


def draws(seed, key, law, params, n):
    """n draws of KEY, from its own stream: seeded by the seed and the key's
    name, so that adding an axis does not change another's values.
    random.Random on a str seeds through SHA-512, and random() is the
    Mersenne Twister, the same in every Python 3; the normal law is drawn
    by Box-Muller here, not by a library routine that could change."""
    rng = random.Random(f'furuta-sim sweep {seed} {key}')
    if law == 'uniform':
        a, b = params
        return [fmt(a + (b - a) * rng.random()) for _ in range(n)]
    m, s = params
    out = []
    while len(out) < n:
        u1 = 1.0 - rng.random()          # (0, 1]: log(u1) is finite
        u2 = rng.random()
        r = math.sqrt(-2.0 * math.log(u1))
        out.append(m + s * r * math.cos(2 * math.pi * u2))
        out.append(m + s * r * math.sin(2 * math.pi * u2))
    return [fmt(v) for v in out[:n]]


def cmd_expand(argv):
    samples = seed = None
    specs = []
    while argv:
        a = argv.pop(0)
        if a in ('--samples', '--seed'):
            v = argv.pop(0)
            if a == '--samples':
                samples = int(v)
            else:
                seed = int(v)
        else:
            specs.append(a)
    grid, rand = [], []
    for spec in specs:
        key, law, values = parse_axis(spec)
        (grid if law == 'grid' else rand).append((key, law, values))
    if rand and samples is None:
        raise SpecError(f'{rand[0][0]}: a random axis ({rand[0][1]}) needs --samples N')
    if samples is not None and not rand:
        raise SpecError('--samples needs a random axis: --grid KEY=uniform(A,B) or KEY=normal(M,S)')
    combos = [[]]
    for key, _, values in grid:
        combos = [c + [f'{key}={v}'] for c in combos for v in values]
    if rand:
        cols = [draws(seed if seed is not None else 1, key, law, params, samples)
                for key, law, params in rand]
        sample = [[f'{rand[k][0]}={cols[k][j]}' for k in range(len(rand))]
                  for j in range(samples)]
        combos = [c + s for c in combos for s in sample]
    width = len(str(len(combos)))
    lines = []
    for i, c in enumerate(combos, 1):
        for pair in c:
            if '\t' in pair or '\n' in pair:
                raise SpecError(f"'{pair}': a value with a tab or line end")
        # NAME: the run number, then the overrides in safe characters
        name = '%0*d' % (width, i) + ''.join('_' + UNSAFE.sub('_', pair) for pair in c)
        lines.append(f'{i}\t{name[:200]}\t' + '\t'.join(c) + '\n')
    sys.stdout.write(''.join(lines))


def read_csv_table(path):
    """The header and the last row of a furuta-sim CSV, and the largest
    |theta| and |theta - theta(0)| on the way (None when absent)."""
    header, last = None, None
    maxa = maxd = th0 = None
    it = None
    with open(path, newline='') as f:
        for line in f:
            line = line.rstrip('\r\n')
            if header is None:
                header = line.split(',')
                it = header.index('theta') if 'theta' in header else None
                continue
            if not line or line.startswith('#'):
                continue
            fields = line.split(',')
            last = fields
            if it is not None and it < len(fields):
                try:
                    th = float(fields[it])
                except ValueError:
                    continue
                if th0 is None:
                    th0, maxa, maxd = th, 0.0, 0.0
                maxa = max(maxa, abs(th))
                maxd = max(maxd, abs(th - th0))
    return header, last, maxa, maxd


def wrap(x):
    """x wrapped into (-pi, pi]: the pendulum's position, 0 upright."""
    w = math.remainder(x, 2 * math.pi)
    return math.pi if w == -math.pi else w


def g17(x):
    return '' if x is None else '%.17g' % x


def cmd_row(outdir, index, status):
    runs = os.path.join(outdir, '.sweep', 'runs.tsv')
    with open(runs) as f:
        for line in f:
            fields = line.rstrip('\n').split('\t')
            if fields[0] == index:
                break
        else:
            raise SpecError(f'{outdir} has no run {index}')
    name = fields[1]
    status = int(status)
    row = {'run': name, 'status': str(status)}
    for pair in fields[2:]:
        k, _, v = pair.partition('=')
        row['=' + k] = v
    csvp = os.path.join(outdir, name + '.csv')
    if not os.path.exists(csvp) and os.path.exists(csvp + '.partial'):
        csvp += '.partial'
    final = {}
    if os.path.exists(csvp):
        header, last, maxa, maxd = read_csv_table(csvp)
        row['csv'] = os.path.relpath(csvp, outdir)
        if header and last:
            for c in ('t', 'phi', 'phidot', 'theta', 'thetadot'):
                if c in header and header.index(c) < len(last):
                    final[c] = last[header.index(c)]
        row['max_abs_theta'] = g17(maxa)
        row['max_abs_dtheta'] = g17(maxd)
    row.update(final)
    if 'theta' in final:
        try:
            row['theta_wrapped'] = g17(wrap(float(final['theta'])))
        except ValueError:
            pass
    # events, and by cause
    ev = os.path.join(outdir, 'events', name + '.csv')
    if not os.path.exists(ev) and os.path.exists(ev + '.partial'):
        ev += '.partial'
    causes = {}
    if os.path.exists(ev):
        with open(ev, newline='') as f:
            lines = f.read().splitlines()[1:]
        for line in lines:
            cause = line.split(',')[-1].strip()
            causes[cause] = causes.get(cause, 0) + 1
        row['events'] = str(len(lines))
    # the --stats lines (and whatever outcome a controller reports there);
    # the rest of stderr is the message of a failed run
    stats, message = {}, []
    log = os.path.join(outdir, 'logs', name + '.stderr')
    if os.path.exists(log):
        with open(log, errors='replace') as f:
            for line in f.read().splitlines():
                m = STAT_LINE.match(line)
                if m:
                    if m.group(1) not in MACHINE_STATS:
                        stats[m.group(1)] = m.group(2)
                else:
                    message.append(line.rstrip('\r'))
    if status != 0:
        msg = ' | '.join(message)
        row['message'] = msg or f'furuta-sim exited with status {status} and no message'
    out = {'row': row, 'causes': causes, 'stats': stats}
    path = os.path.join(outdir, '.sweep', 'rows', index + '.json')
    with open(path + '.tmp', 'w') as f:
        json.dump(out, f)
    os.replace(path + '.tmp', path)


FIXED = ['status', 't', 'phi', 'phidot', 'theta', 'thetadot', 'theta_wrapped',
         'events', 'max_abs_theta', 'max_abs_dtheta']


def cmd_summarize(outdir, keys):
    rows = []
    with open(os.path.join(outdir, '.sweep', 'runs.tsv')) as f:
        for line in f:
            fields = line.rstrip('\n').split('\t')
            path = os.path.join(outdir, '.sweep', 'rows', fields[0] + '.json')
            if os.path.exists(path):
                with open(path) as g:
                    rows.append(json.load(g))
            else:
                row = {'run': fields[1], 'message': 'no result: the run did not finish'}
                for pair in fields[2:]:
                    k, _, v = pair.partition('=')
                    row['=' + k] = v
                rows.append({'row': row, 'causes': {}, 'stats': {}})
    causes, stats = [], []
    for r in rows:
        causes += [c for c in r['causes'] if c not in causes]
        stats += [s for s in r['stats'] if s not in stats]
    causes.sort()
    taken = set(['run'] + keys + FIXED + ['csv', 'message'])
    cause_cols = ['events_' + c for c in causes]
    stat_cols = [s for s in stats if s not in taken and 'events_' + s not in cause_cols]
    header = ['run'] + keys + FIXED + cause_cols + stat_cols + ['csv', 'message']
    failed, unfinished, reasons = 0, 0, {}
    tmp = os.path.join(outdir, 'summary.csv.tmp')
    with open(tmp, 'w', newline='') as f:
        w = csv.writer(f, lineterminator='\n')
        w.writerow(header)
        for r in rows:
            row = r['row']
            cells = [row.get('run', '')] + [row.get('=' + k, '') for k in keys]
            cells += [row.get(c, '') for c in FIXED]
            done = 'status' in row
            cells += [str(r['causes'].get(c, 0)) if done else '' for c in causes]
            cells += [r['stats'].get(s, '') for s in stat_cols]
            cells += [row.get('csv', ''), row.get('message', '')]
            w.writerow(cells)
            if not done:
                unfinished += 1
            elif row['status'] != '0':
                failed += 1
                why = 'status %s: %s' % (row['status'], row.get('message', '').split(' | ')[-1])
                reasons.setdefault(why, []).append(row['run'])
    os.replace(tmp, os.path.join(outdir, 'summary.csv'))
    total = len(rows)
    also = f', {unfinished} without a result' if unfinished else ''
    say(f'{total} runs: {total - failed - unfinished} succeeded, {failed} failed{also}; '
        f'summary in {os.path.join(outdir, "summary.csv")}')
    for why, names in sorted(reasons.items(), key=lambda kv: -len(kv[1])):
        say(f'  {len(names)} failed with {why} (e.g. {names[0]})')
    return 3 if failed or unfinished else 0


def say(msg):
    sys.stderr.write('tools/sweep: ' + msg + '\n')


def main(argv):
    try:
        if argv[0] == 'expand':
            cmd_expand(argv[1:])
            return 0
    except SpecError as e:
        say(f'error: --grid {e}')
        return 2
    try:
        if argv[0] == 'row':
            cmd_row(*argv[1:])
            return 0
        if argv[0] == 'summarize':
            return cmd_summarize(argv[1], argv[2:])
    except SpecError as e:
        say(f'error: {e}')
        return 1
    raise SystemExit(f'sweeplib.py: unknown command {argv[0]}')


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
