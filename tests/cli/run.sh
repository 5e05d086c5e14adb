#!/bin/sh
# Command-line behaviour of the built binary: help, version, misuse, -o,
# --events, --stats, stdin, describe, determinism, failure exit statuses.
# Usage: run.sh FURUTA_SIM DIR   (DIR holds small.ini)
set -u
bin=$1
dir=$2
. "${0%/*}/../check.sh"

sc=$dir/small.ini

run help 0 --help
has help.out "Usage: furuta-sim"
has help.out "Exit status"
empty help.err

run version 0 --version
has version.out "furuta-sim "
has version.out "SUNDIALS"

run badopt 2 --frobnicate "$sc"
has badopt.err "unknown option '--frobnicate'"
empty badopt.out

run noscenario 2
has noscenario.err "no scenario given"

run twoscenarios 2 "$sc" "$sc"
has twoscenarios.err "more than one scenario"

run setnoarg 2 "$sc" --set
has setnoarg.err "needs an argument"

# a plain run: header, 101 rows, deterministic
run plain 0 "$sc"
head -n 1 "$tmp/plain.out" | grep -qx 't,phi,phidot,theta,thetadot,tau_u,tau_f,mode,energy' \
    || fail "plain: wrong header: $(head -n 1 "$tmp/plain.out")"
[ "$(wc -l <"$tmp/plain.out")" -eq 102 ] || fail "plain: $(wc -l <"$tmp/plain.out") lines, want 102"
tail -n 1 "$tmp/plain.out" | grep -q '^1,' || fail "plain: last row is not at t = 1"
empty plain.err
run plain2 0 "$sc"
cmp -s "$tmp/plain.out" "$tmp/plain2.out" || fail "two runs differ"

# stdin
run stdin 0 - <"$sc"
cmp -s "$tmp/plain.out" "$tmp/stdin.out" || fail "stdin run differs from file run"

# -o writes the file and nothing to stdout
run ofile 0 -o "$tmp/o.csv" "$sc"
empty ofile.out
cmp -s "$tmp/plain.out" "$tmp/o.csv" || fail "-o file differs from stdout"
ls "$tmp" | grep -q '\.tmp\.' && fail "-o left a temporary file"

# --events: header and a breakaway first
run events 0 --events "$tmp/ev.csv" "$sc"
head -n 1 "$tmp/ev.csv" | grep -qx 't,from_mode,to_mode,cause' || fail "events: wrong header"
sed -n 2p "$tmp/ev.csv" | grep -q ',0,1,breakaway$' || fail "events: first is not a breakaway: $(sed -n 2p "$tmp/ev.csv")"
cmp -s "$tmp/plain.out" "$tmp/events.out" || fail "--events changed the trajectory"

# --stats on stderr only
run stats 0 --stats "$sc"
has stats.err "steps = "
has stats.err "rhs_evals = "
has stats.err "events = "
cmp -s "$tmp/plain.out" "$tmp/stats.out" || fail "--stats changed stdout"

# --set overrides, and its errors name --set
run set 0 --set output.dt=0.1 "$sc"
[ "$(wc -l <"$tmp/set.out")" -eq 12 ] || fail "--set output.dt=0.1: $(wc -l <"$tmp/set.out") lines, want 12"
run setbad 2 --set solver.rtol=abc "$sc"
has setbad.err "--set solver.rtol=abc"
empty setbad.out

# --unset removes a key (its default back): friction.model=none on a
# scenario with tau_v is refused by --set alone, and runs with --unset;
# the run is the one of a scenario without the [friction] keys
vs=$dir/../../scenarios/viscous-spin.ini
refused nonealone 2 "\\[friction\\] tau_v: key not used by model = none" --set friction.model=none "$vs"
run unset 0 --set friction.model=none --unset friction.tau_v "$vs"
empty unset.err
grep -v -e '^model = viscous' -e '^tau_v = ' "$vs" >"$tmp/nofriction.ini"
run nofriction 0 "$tmp/nofriction.ini"
cmp -s "$tmp/unset.out" "$tmp/nofriction.out" || fail "--unset friction.tau_v: not the run without the key"
# in order with --set: unset then set gives the value, set then unset the default
run unsetset 0 --unset output.dt --set output.dt=0.5 "$sc"
[ "$(wc -l <"$tmp/unsetset.out")" -eq 4 ] || fail "--unset then --set output.dt=0.5: $(wc -l <"$tmp/unsetset.out") lines, want 4"
run setunset 0 --set output.dt=0.5 --unset output.dt "$sc"
[ "$(wc -l <"$tmp/setunset.out")" -eq 1002 ] || fail "--set then --unset output.dt: $(wc -l <"$tmp/setunset.out") lines, want 1002 (dt 0.001)"
# a required key removed is missing, as if the file lacked it
refused unsetreq 2 "t_end" --unset solver.t_end "$sc"
# validated as --set is, with the same messages naming --unset
refused unsetkey 2 "--unset friction.tau_vv: \[friction\] unknown key 'tau_vv' (known: model," --unset friction.tau_vv "$vs"
refused unsetsec 2 "--unset frictio.tau_v: unknown section \[frictio\] (known: \[model\]" --unset frictio.tau_v "$vs"
refused unsetdot 2 "--unset frictiontau_v: expected SECTION.KEY (no '.'" --unset frictiontau_v "$vs"
refused unseteq 2 "--unset friction.tau_v=3: expected SECTION.KEY (a key is removed" --unset friction.tau_v=3 "$vs"
refused setnoeq 2 "--set friction.tau_v: expected SECTION.KEY=VALUE (no '=')" --set friction.tau_v "$vs"
refused unsetnoarg 2 "needs an argument" "$vs" --unset
# every command that takes --set takes --unset
for c in describe equilibria linearize; do
    run "unset_$c" 0 $c --set friction.model=none --unset friction.tau_v "$vs"
done
run unset_gains 0 gains --about upright --omega1 8 --zeta1 0.7 --omega2 12 --zeta2 0.7 \
    --set friction.model=none --unset friction.tau_v "$vs"
grep -q '^tau_v' "$tmp/unset_describe.out" && fail "describe after --unset friction.tau_v still has tau_v"

# describe gives a scenario that gives the identical run
run describe 0 describe "$sc"
"$bin" - <"$tmp/describe.out" >"$tmp/redescribed.out" 2>"$tmp/redescribed.err" \
    || fail "describe output is not accepted: $(cat "$tmp/redescribed.err")"
cmp -s "$tmp/plain.out" "$tmp/redescribed.out" || fail "describe output gives a different run"

# the stick tie end to end (tie.ini; MODEL.md: |tau_stick| <= tau_s sticks):
# the arm comes to rest at t = 1/6 with tau_stick = tau_s exactly and stays
# stuck, phidot exactly 0 from then on, at phi = -1/12; one stick event
run tie 0 --events "$tmp/tie.csv" "$dir/tie.ini"
empty tie.err
awk -F, 'NR == 1 { next }
         $1 >= 0.25 && ($3 != "0" || $8 != "0" || $7 != "0.015625") { bad = 1 }
         $1 >= 0.25 { d = $2 + 1 / 12; if (d > 1e-12 || d < -1e-12) bad = 1 }
         END { if (NR != 10 || $1 != "1") bad = 1; exit bad }' "$tmp/tie.out" \
    || fail "tie: the arm does not stay stuck at phi = -1/12: $(cat "$tmp/tie.out")"
awk -F, 'NR == 1 { if ($0 != "t,from_mode,to_mode,cause") bad = 1; next }
         NR == 2 { d = $1 - 1 / 6; if (d > 1e-12 || d < -1e-12 || $2 != "-1" || $3 != "0" || $4 != "stick") bad = 1 }
         END { if (NR != 2) bad = 1; exit bad }' "$tmp/tie.csv" \
    || fail "tie: events are not one stick at t = 1/6: $(cat "$tmp/tie.csv")"

# solver failure: status 3, time and reason named, rows so far kept, -o
# leaves no file
run solver 3 --set solver.max_steps=1 "$sc"
has solver.err "t = "
has solver.err "max_steps"
[ "$(wc -l <"$tmp/solver.out")" -ge 2 ] || fail "solver failure: rows written before it were lost"
run solver_o 3 --set solver.max_steps=1 -o "$tmp/failed.csv" "$sc"
[ -e "$tmp/failed.csv" ] && fail "-o left a file after a solver failure"
ls "$tmp" | grep -q '\.tmp\.' && fail "-o left a temporary file after a failure"

# an existing -o file is kept when the run fails
echo keep >"$tmp/keep.csv"
run keep 3 --set solver.max_steps=1 -o "$tmp/keep.csv" "$sc"
grep -qx keep "$tmp/keep.csv" || fail "a failed run replaced the existing -o file"

# output failure: status 4 and a message
if [ -w /dev/full ]; then
    "$bin" "$sc" >/dev/full 2>"$tmp/full.err"
    st=$?
    [ "$st" -eq 4 ] || fail "/dev/full: exit status $st, want 4"
    has full.err "furuta-sim: writing standard output: No space left on device"
fi

# a reader that stops early: quiet, the simulator ended by SIGPIPE (status
# 128 + 13 in the shell). No pipefail in POSIX sh: the status goes through a
# file.
{ "$bin" --set solver.t_end=100 "$sc" 2>"$tmp/head.err"; echo $? >"$tmp/head.status"; } \
    | head -n 3 >/dev/null
[ "$(cat "$tmp/head.status")" -eq 141 ] || fail "a reader that stops early: exit status $(cat "$tmp/head.status"), want 141 (SIGPIPE)"
empty head.err

# a scenario error writes nothing to stdout
run missing 2 "$tmp/nonexistent.ini"
empty missing.out
has missing.err "nonexistent.ini"

# .npy output: a structured array with the CSV's columns, bit for bit
run npy 0 -o "$tmp/o.npy" "$sc"
empty npy.out
[ "$(head -c 6 "$tmp/o.npy" | od -An -c | tr -d ' ')" = '223NUMPY' ] || fail "o.npy lacks the NumPy magic"
run npyfmt 0 --format npy "$sc" >/dev/null
run npybad 2 --format xml "$sc"
{ "$bin" --format npy "$sc" 2>"$tmp/npypipe.err"; echo $? >"$tmp/npypipe.status"; } | cat >/dev/null
[ "$(cat "$tmp/npypipe.status")" -eq 4 ] || fail "npy to a pipe: exit status $(cat "$tmp/npypipe.status"), want 4"
has npypipe.err "npy output needs a file it can seek in"
if /usr/bin/python3 -c 'import numpy' 2>/dev/null; then
    /usr/bin/python3 - "$tmp/o.npy" "$tmp/plain.out" <<'PY' || fail "numpy.load round trip"
import sys, numpy
a = numpy.load(sys.argv[1])
lines = open(sys.argv[2]).read().splitlines()
names = lines[0].split(",")
assert a.dtype.names == tuple(names), (a.dtype.names, names)
assert a.shape == (len(lines) - 1,), a.shape
for i, line in enumerate(lines[1:]):
    for name, text in zip(names, line.split(",")):
        assert a[name][i] == float(text), (i, name, a[name][i], text)
PY
else
    skip "numpy round trip" "python3-numpy not installed; tools/test installs it"
fi

finish "command-line"
