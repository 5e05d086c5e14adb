#!/usr/bin/env python3
"""Test 'scenario-keys': the scenario key table (src/scenario_keys.c, as
keys_dump prints it) is the single source; what repeats its facts must agree
with it:

- furuta-sim-scenario(5) (its scdoc source, SECTIONS): one entry for every
  key under its section's heading and no other key; each entry states the
  key's default ("Default X", or "default KEY" for a default taken from
  another key) or says "required", states no other default, gives the
  range ("> 0", "in (0, 1)", ...) and the unit in brackets, and names every
  word a word-valued key accepts;
- the bash completion: the same SECTION.KEY list, and for each word-valued
  key the words the binary accepts (from its "known: ..." message), and the
  columns the binary knows;
- tests/bad/generated.txt: a "key" record for every key and no other, with
  the classes of its kind and range;
- the binary: describe of a minimal scenario writes the table's defaults.

Usage: keys.py KEYS_DUMP FURUTA_SIM SCENARIO_5_SCD COMPLETION GENERATED_TXT
               VALID_INI
"""
import re
import subprocess
import sys

failures = []


def bad(msg):
    failures.append(msg)


def table(dump):
    out = subprocess.run([dump], check=True, capture_output=True,
                         text=True).stdout
    keys = []
    for line in out.splitlines():
        f = [None if x == '-' else x for x in line.split('\t')]
        sec, name, kind, rng, rng_doc, dflt, dflt_key, unit = f
        keys.append(dict(sec=sec, name=name, kind=kind, range=rng,
                         range_doc=rng_doc, dflt=dflt, dflt_key=dflt_key,
                         unit=unit))
    return keys


WORD_KINDS = {'bool', 'method', 'friction', 'pfriction', 'input', 'about',
              'interp', 'velocity'}


def accepted_words(exe, valid, sec, name):
    """The words the loader accepts for a word-valued key, from its
    message for a word it does not."""
    r = subprocess.run([exe, '--set', f'{sec}.{name}=no_such_word', valid],
                       capture_output=True, text=True)
    m = re.search(r'\(known: ([^)]*)\)', r.stderr) or \
        re.search(r'expected (\w+) or (\w+)', r.stderr)
    if r.returncode != 2 or m is None:
        bad(f'[{sec}] {name}: no list of words from the binary: '
            f'{r.stderr.strip()!r}')
        return set()
    if m.re.pattern.startswith(r'\(known'):
        return set(m.group(1).split(', '))
    return {m.group(1), m.group(2)}


def man_entries(scd):
    """{(section, name): (names of the entry, its body)} of SECTIONS."""
    lines = open(scd, encoding='utf-8').read().splitlines()
    entries, order = {}, []
    in_sections, sec, names, body = False, None, None, []

    def close():
        if names:
            text = ' '.join(body)
            text = re.sub(r'\s+', ' ', text.replace('*', '')
                          .replace('\\', '')).strip()
            for n in names:
                if (sec, n) in entries:
                    bad(f'furuta-sim-scenario(5): [{sec}] {n} has two '
                        'entries')
                entries[(sec, n)] = (names, text)
                order.append((sec, n))

    for line in lines:
        if line.startswith('# '):
            close()
            names = None
            in_sections = line == '# SECTIONS'
            continue
        if not in_sections:
            continue
        m = re.match(r'^## \[([a-z_]+)\]', line)
        if m:
            close()
            sec, names = m.group(1), None
            continue
        m = re.match(r'^\*([A-Za-z_0-9]+)\*((?:, \*[A-Za-z_0-9]+\*)*)\s*$',
                     line)
        if m and sec:
            close()
            names = [m.group(1)] + re.findall(r'\*([A-Za-z_0-9]+)\*',
                                              m.group(2))
            body = []
            continue
        if line.startswith('\t') or (line == '' and names):
            if names:
                body.append(line)
            continue
        close()
        names = None
    close()
    return entries, order


def follows(text, pos, value):
    """value is at text[pos:] as a whole token."""
    if not text.startswith(value, pos):
        return False
    rest = text[pos + len(value):]
    return rest == '' or rest[0] in ' ;:),(' or \
        (rest[0] == '.' and (len(rest) == 1 or rest[1] == ' '))


def has_unit(text, unit):
    """unit is one of the parts of a [...] of text ("[N m, or V]", "[kg
    m^2; delta in kg m^2/s^2]")."""
    for group in re.findall(r'\[([^\]]*)\]', text):
        for part in re.split(r'[,;]', group):
            part = part.strip()
            if part == unit or part.endswith(' ' + unit):
                return True
    return False


def check_man(keys, scd, words):
    entries, order = man_entries(scd)
    want = [(k['sec'], k['name']) for k in keys]
    for sk in want:
        if sk not in entries:
            bad(f'furuta-sim-scenario(5): no entry for [{sk[0]}] {sk[1]}')
    for sk in order:
        if sk not in want:
            bad(f'furuta-sim-scenario(5): [{sk[0]}] {sk[1]} is no key')
    # the sections in the table's order
    secs = list(dict.fromkeys(k['sec'] for k in keys))
    page_secs = list(dict.fromkeys(s for s, _ in order))
    if page_secs != secs:
        bad(f'furuta-sim-scenario(5): sections {page_secs}, the table has '
            f'{secs}')
    by_key = {(k['sec'], k['name']): k for k in keys}
    seen = set()
    for k in keys:
        sk = (k['sec'], k['name'])
        if sk not in entries:
            continue
        names, text = entries[sk]
        low = text.lower()
        where = f"furuta-sim-scenario(5): [{k['sec']}] {k['name']}"
        d = k['dflt'] or k['dflt_key']
        if d is not None:
            if not any(follows(text, m.end(), d)
                       for m in re.finditer(r'(?i)\bdefault ', text)):
                bad(f'{where}: does not say "Default {d}"')
        elif 'required' not in low:
            bad(f'{where}: has no default in the table but does not say '
                '"required"')
        if k['range_doc'] and k['range_doc'] not in text:
            bad(f"{where}: does not give the range {k['range_doc']!r}")
        if k['unit'] and not has_unit(text, k['unit']):
            bad(f"{where}: does not give the unit [{k['unit']}]")
        for w in words.get(sk, ()):
            if not re.search(r'\b%s\b' % re.escape(w), text):
                bad(f'{where}: does not name the word {w}')
        # no default the table does not have
        group = tuple(names)
        if (k['sec'], group) in seen:
            continue
        seen.add((k['sec'], group))
        defaults = [by_key[(k['sec'], n)]['dflt'] or
                    by_key[(k['sec'], n)]['dflt_key']
                    for n in names if (k['sec'], n) in by_key]
        for m in re.finditer(r'(?i)\bdefault ', text):
            if not any(d and follows(text, m.end(), d) for d in defaults):
                bad(f"furuta-sim-scenario(5): [{k['sec']}] "
                    f"{', '.join(names)}: states a default the table does "
                    f"not have: ...{text[m.start():m.end() + 30]}...")


def check_completion(keys, path, words, columns):
    src = open(path, encoding='utf-8').read()
    m = re.search(r"_furuta_sim_keys='([^']*)'", src)
    if m is None:
        bad('completion: no _furuta_sim_keys list')
        return
    have = m.group(1).split()
    want = [f"{k['sec']}.{k['name']}" for k in keys]
    for k in sorted(set(want) - set(have)):
        bad(f'completion: the key {k} does not complete')
    for k in sorted(set(have) - set(want)):
        bad(f'completion: {k} completes but is no key')
    if len(have) != len(set(have)):
        bad('completion: a key is listed twice')
    m = re.search(r'_furuta_sim_values\(\) \{(.*?)\n\}', src, re.S)
    arms = {}
    if m is None:
        bad('completion: no _furuta_sim_values')
    else:
        body = m.group(1).replace('\\\n', ' ')
        for a in re.finditer(r'^\s*([a-z_.]+)\) echo ([^;]*);;', body, re.M):
            arms[a.group(1)] = set(a.group(2).split())
    for (sec, name), ws in words.items():
        k = f'{sec}.{name}'
        if arms.get(k) != ws:
            bad(f'completion: {k} completes to {sorted(arms.get(k, []))}, '
                f'the loader takes {sorted(ws)}')
    for k in arms:
        if tuple(k.split('.', 1)) not in words:
            bad(f'completion: values for {k}, which takes no word')
    m = re.search(r"_furuta_sim_columns='([^']*)'", src)
    if m is None or set(m.group(1).split()) != columns:
        bad(f'completion: columns {m and sorted(m.group(1).split())}, the '
            f'binary knows {sorted(columns)}')


def check_catalogue(keys, path):
    recs = {}
    for line in open(path, encoding='utf-8'):
        if line.startswith('key|'):
            f = line.rstrip('\n').split('|')
            recs[f[1]] = set(f[4].split())
    for k in keys:
        name = f"{k['sec']}.{k['name']}"
        if name not in recs:
            bad(f'tests/bad/generated.txt: no key record for {name}')
            continue
        cls = recs.pop(name)
        if k['kind'] not in cls:
            bad(f"tests/bad/generated.txt: {name}: classes {sorted(cls)} "
                f"lack its kind {k['kind']}")
        if k['range'] != 'any':
            r = 'int' + k['range'] if k['kind'] == 'int' and \
                k['range'] == 'nonneg' else k['range']
            if r not in cls:
                bad(f'tests/bad/generated.txt: {name}: classes '
                    f'{sorted(cls)} lack its range {r}')
    for name in recs:
        bad(f'tests/bad/generated.txt: key record for {name}, which is no '
            'key')


def check_describe(keys, exe):
    """describe of a scenario that gives only what is required writes the
    table's defaults (for the keys it writes)."""
    scenario = ('[model]\nalpha = 1\nbeta = 1\ngamma = 0.5\ndelta = 1\n'
                '[solver]\nt_end = 1\n')
    r = subprocess.run([exe, 'describe', '-'], input=scenario,
                       capture_output=True, text=True)
    if r.returncode != 0:
        bad(f'describe of a minimal scenario failed: {r.stderr.strip()}')
        return
    got, sec = {}, None
    for line in r.stdout.splitlines():
        m = re.match(r'^\[([a-z_]+)\]$', line)
        if m:
            sec = m.group(1)
        m = re.match(r'^([A-Za-z_0-9]+) = (.*)$', line)
        if m:
            got[(sec, m.group(1))] = m.group(2)
    checked = 0
    for k in keys:
        v = got.get((k['sec'], k['name']))
        if v is None or k['dflt'] is None:
            continue
        checked += 1
        same = float(v) == float(k['dflt']) if k['kind'] in ('real', 'int') \
            else v == k['dflt']
        if not same:
            bad(f"describe: [{k['sec']}] {k['name']} = {v}, the table's "
                f"default is {k['dflt']}")
    if checked < 20:
        bad(f'describe: only {checked} defaults checked')


def main():
    dump, exe, scd, completion, generated, valid = sys.argv[1:7]
    keys = table(dump)
    if len(keys) < 60:
        bad(f'only {len(keys)} keys in the table')
    words = {(k['sec'], k['name']): accepted_words(exe, valid, k['sec'],
                                                   k['name'])
             for k in keys if k['kind'] in WORD_KINDS}
    r = subprocess.run([exe, '--set', 'output.columns=no_such_column',
                        valid], capture_output=True, text=True)
    m = re.search(r'\(known: ([^)]*)\)', r.stderr)
    columns = set(m.group(1).split(', ')) if m else set()
    if not columns:
        bad(f'no column list from the binary: {r.stderr.strip()!r}')
    check_man(keys, scd, words)
    check_completion(keys, completion, words, columns)
    check_catalogue(keys, generated)
    check_describe(keys, exe)
    for f in failures:
        print('FAIL:', f, file=sys.stderr)
    if failures:
        return 1
    print(f'scenario-keys: {len(keys)} keys; man page, completion, '
          'catalogue and describe agree with the table')
    return 0


if __name__ == '__main__':
    sys.exit(main())
