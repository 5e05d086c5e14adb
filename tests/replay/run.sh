#!/bin/sh
# furuta-sim replay, end to end: the real binary on recordings whose answer
# is known in closed form (gen_exact.py), its CSV summary, -o DIR, and its
# errors.  usage: run.sh FURUTA_SIM SOURCE_ROOT
set -u
bin=$1 root=$2
here=$root/tests/replay
. "$root/tests/check.sh"
command -v python3 >/dev/null || { echo "python3 missing: skipped"; exit 77; }

python3 "$here/gen_exact.py" 0 >"$tmp/rec.csv" || fail "gen_exact.py 0"
python3 "$here/gen_exact.py" 0.004 >"$tmp/late.csv" || fail "gen_exact.py 0.004"
cp "$tmp/rec.csv" "$tmp/rec2.csv"

# field F of the summary line of recording R and horizon H
field() {
    awk -F, -v r="$2" -v h="$3" -v f="$4" \
        '$1 == r && $2 == h { print $f; n++ } END { if (n != 1) exit 1 }' \
        "$tmp/$1" || fail "$1: no single line $2,$3"
}
# A <= B, numerically
below() {
    awk -v a="$2" -v b="$3" 'BEGIN { exit !(a + 0 <= b + 0) }' \
        || fail "$1: $2 is not <= $3"
}

# 1. The exact replay: the simulation reproduces the closed form at every
#    sample (the solver's tolerance, rtol 1e-12), so an input that is not
#    held from sample to sample, or a start that is not the measured
#    state, fails.
run exact 0 replay "$here/exact.ini" "$tmp/rec.csv"
empty exact.err
has exact.out '^recording,horizon,n,rms_phi,max_phi,rms_theta,max_theta,tp_n,tp_max_theta$'
below exact.max_phi "$(field exact.out "$tmp/rec.csv" open 5)" 1e-9
below exact.max_theta "$(field exact.out "$tmp/rec.csv" open 7)" 1e-9
n=$(field exact.out "$tmp/rec.csv" open 3)
# the first sample with a rate estimate: the fit's half-width
# 1.3735/15 s = 0.09157 s from the start, i.e. sample 23 of 1001
[ "$n" = 978 ] || fail "exact: $n samples compared, want 978 (1001 - 23)"

# 2. The input delay: a recording whose input acted one sample late is
#    reproduced exactly with --delay 0.004, and visibly not without; the
#    scenario's input.delay is the default (delayed.ini: exact.ini with a
#    table input delayed by 0.004 s).
run late 0 replay --delay 0.004 "$here/exact.ini" "$tmp/late.csv"
below late.max_phi "$(field late.out "$tmp/late.csv" open 5)" 1e-9
sed 's/^type = none/type = table\nfile = exact.ini.table\ndelay = 0.004/' \
    "$here/exact.ini" >"$tmp/delayed.ini"
printf 't,tau_u\n0,0\n' >"$tmp/exact.ini.table"
run late_ini 0 replay "$tmp/delayed.ini" "$tmp/late.csv"
below late_ini.max_phi "$(field late_ini.out "$tmp/late.csv" open 5)" 1e-9
run late_neg 2 replay --delay -1 "$here/exact.ini" "$tmp/late.csv"
has late_neg.err 'delay'
run late0 0 replay "$here/exact.ini" "$tmp/late.csv"
below late0.max_phi 1e-6 "$(field late0.out "$tmp/late.csv" open 5)"

# 3. Horizons and pooling: runs restarted every H from the measured state;
#    a run of H seconds from t_first + jH fits when it ends by 4 s.
run horizon 0 replay --horizon 0.5,1 --horizon 0.25 "$here/exact.ini" \
    "$tmp/rec.csv" "$tmp/rec2.csv"
for h in 0.5 1 0.25; do
    want=$(awk -v h="$h" 'BEGIN { t0 = 0.092; n = 0
        for (j = 0; t0 + j * h + h <= 4 + 1e-9; j++) n++; print n }')
    got=$(field horizon.out "$tmp/rec.csv" "$h" 3)
    [ "$got" = "$want" ] || fail "horizon $h: $got runs, want $want"
    all=$(field horizon.out all "$h" 3)
    [ "$all" = $((2 * want)) ] || fail "horizon $h: pooled $all, want $((2 * want))"
    [ "$(field horizon.out all "$h" 4)" = "$(field horizon.out "$tmp/rec.csv" "$h" 4)" ] \
        || fail "horizon $h: the pooled RMS of two equal recordings differs"
done
lines=$(wc -l <"$tmp/horizon.out")
[ "$lines" -eq 13 ] || fail "horizon: $lines lines, want 13 (header, 4 per recording, 4 pooled)"

# Trimming: as if the recording began 1 s later and ended 1 s earlier
# (the counts are checked; the errors are not exact any more, the rate
# estimate at the new start sees the input's switches).
run trim 0 replay --trim-start 1 --trim-end 1 --horizon 0.5 "$here/exact.ini" "$tmp/rec.csv"
n=$(field trim.out "$tmp/rec.csv" open 3)
# samples 250..750 remain (501), the first 23 have no rate estimate
[ "$n" = 478 ] || fail "trim: $n samples compared, want 478"
[ "$(field trim.out "$tmp/rec.csv" 0.5 3)" = 3 ] || fail "trim: not 3 runs of 0.5 s"
run trimall 2 replay --trim-start 3 --trim-end 1 "$here/exact.ini" "$tmp/rec.csv"
has trimall.err 'after trimming'
empty trimall.out

# 4. -o DIR: the simulated trajectory at the recording's samples.
mkdir "$tmp/out"
run dir 0 replay -o "$tmp/out" "$here/exact.ini" "$tmp/rec.csv"
has out/rec.replay.csv '^t,phi,phidot,theta,thetadot,u,tau_u$'
rows=$(($(wc -l <"$tmp/out/rec.replay.csv") - 1))
[ "$rows" -eq 978 ] || fail "dir: $rows rows, want 978"
worst=$(awk -F, 'NR == FNR { if (FNR > 1) phi[$1 + 0] = $2; next }
    FNR > 1 { d = $2 - phi[$1 + 0]; if (d < 0) d = -d; if (d > m) m = d }
    END { printf "%.3g\n", m }' "$tmp/rec.csv" "$tmp/out/rec.replay.csv")
below dir.phi "$worst" 1e-9
# the input column is the recording's, as held
worst=$(awk -F, 'NR == FNR { if (FNR > 1) u[$1 + 0] = $4; next }
    FNR > 1 { d = $7 - u[$1 + 0]; if (d < 0) d = -d; if (d > m) m = d }
    END { printf "%.3g\n", m }' "$tmp/rec.csv" "$tmp/out/rec.replay.csv")
[ "$worst" = 0 ] || fail "dir: tau_u differs from the recording's by $worst"
[ -z "$(ls "$tmp/out" | grep partial)" ] || fail "dir: a .partial file left"

# 5. Turning points against a closed form: a pendulum with Coulomb friction
#    alone (turning.py: each half swing loses tau_c times its travel) from
#    theta = pi + 0.3 at rest, recorded at 500 Hz exactly. Replayed with
#    the same model, the measured turning points are the closed form's (to
#    the sampling's bound a (w h / 2)^2 / 2 = 1.7e-5 rad) and the simulated
#    ones the same; replayed without friction, the simulated ones stay at
#    the initial energy's amplitude, each compared with the measured one of
#    its rank, and after the recorded pendulum has stuck with the value it
#    rests at.
cat >"$tmp/coulomb.ini" <<EOT
[model]
alpha = 3e-4
beta = 1.3e-4
gamma = 0
delta = 0.015
[pendulum_friction]
model = coulomb
tau_c = 1e-4
[initial]
theta = 3.4415926535897931
[input]
type = none
[solver]
t_end = 8
rtol = 1e-12
atol = 1e-14
[output]
dt = 0.002
columns = t,phi,theta
precision = 17
EOT
"$bin" "$tmp/coulomb.ini" >"$tmp/coulomb.csv" || fail "simulating coulomb.ini"
python3 "$here/turning.py" 0.3 0.015 1e-4 >"$tmp/closed.txt" \
    || fail "turning.py"
mkdir "$tmp/tp"
run tp_same 0 replay -o "$tmp/tp" "$tmp/coulomb.ini" "$tmp/coulomb.csv"
sed 's/^tau_c = 1e-4$/tau_c = 0/' "$tmp/coulomb.ini" >"$tmp/free.ini"
mkdir "$tmp/tp0"
run tp_free 0 replay -o "$tmp/tp0" "$tmp/free.ini" "$tmp/coulomb.csv"
# the closed form's amplitudes but the last (the stuck one: no reversal
# follows it), against |theta_meas - pi| and |theta_sim - pi| in order
nclosed=$(($(wc -l <"$tmp/closed.txt") - 1))
[ "$nclosed" -ge 15 ] || fail "turning.py: only $nclosed turning points"
worst=$(awk -F, -v n="$nclosed" 'NR == FNR { a[FNR] = $1; next }
    FNR > 1 { k++; pi = 3.141592653589793
        m = $2 - pi; m = m < 0 ? -m : m; s = $4 - pi; s = s < 0 ? -s : s
        d = m - a[k]; d = d < 0 ? -d : d; if (d > w) w = d
        d = s - a[k]; d = d < 0 ? -d : d; if (d > w) w = d }
    END { if (k != n) { print "count " k " want " n; exit 1 }
          printf "%.3g\n", w }' "$tmp/closed.txt" "$tmp/tp/coulomb.turning.csv") \
    || fail "tp_same: $worst"
below tp_same.closed_form "$worst" 2e-5
[ "$(field tp_same.out "$tmp/coulomb.csv" open 8)" = "$nclosed" ] \
    || fail "tp_same: tp_n is not $nclosed"
below tp_same.tp_max "$(field tp_same.out "$tmp/coulomb.csv" open 9)" 2e-5
# without friction: every simulated turning point at the same amplitude
# (to twice the sampling's bound); paired, the errors are that amplitude
# less the closed form's; unpaired (the recorded pendulum stuck), the
# recording's value is the one it rests at, the last closed-form amplitude
awk -F, 'FNR > 1 { s = $4 - 3.141592653589793; s = s < 0 ? -s : s
        if (FNR == 2) a0 = s; d = s - a0; d = d < 0 ? -d : d
        if (d > w) w = d }
    END { exit !(FNR > 25 && w < 4e-5) }' "$tmp/tp0/coulomb.turning.csv" \
    || fail "tp_free: the frictionless turning points are not constant"
rest=$(tail -n 1 "$tmp/closed.txt")
worst=$(awk -F, -v n="$nclosed" -v rest="$rest" 'NR == FNR { a[FNR] = $1; next }
    FNR > 1 { k++; pi = 3.141592653589793
        s = $4 - pi; s = s < 0 ? -s : s; m = $2 - pi; m = m < 0 ? -m : m
        if (k <= n) {
            want = s - a[k]; want = want < 0 ? -want : want
            got = $4 - $2; got = got < 0 ? -got : got; d = got - want
        } else {
            if ($1 != $3) { print "row " k " paired"; exit 1 }
            d = (m - rest) * 1000   # exact: held to 4e-8
        }
        d = d < 0 ? -d : d; if (d > w) w = d }
    END { if (k <= n) { print "no unpaired row"; exit 1 }
          printf "%.3g\n", w }' "$tmp/closed.txt" "$tmp/tp0/coulomb.turning.csv") \
    || fail "tp_free: $worst"
below tp_free.errors "$worst" 4e-5
# --theta-offset adds to the recorded theta: the recording less 1 (exact
# for theta in [2, 4)) replayed with --theta-offset 1 gives the same lines
awk -F, 'NR == 1 { print; next } { printf "%s,%s,%.17g\n", $1, $2, $3 - 1 }' \
    "$tmp/coulomb.csv" >"$tmp/low.csv"
run offset 0 replay --theta-offset 1 "$tmp/coulomb.ini" "$tmp/low.csv"
sed "s|$tmp/low.csv|REC|" "$tmp/offset.out" >"$tmp/offset.cmp"
sed "s|$tmp/coulomb.csv|REC|" "$tmp/tp_same.out" >"$tmp/same.cmp"
cmp -s "$tmp/offset.cmp" "$tmp/same.cmp" \
    || fail "offset: --theta-offset 1 differs: $(cat "$tmp/offset.cmp")"
run offset_bad 2 replay --theta-offset 1e400 "$tmp/coulomb.ini" "$tmp/low.csv"
has offset_bad.err 'theta-offset'
empty offset_bad.out

# 6. Errors: exit 2 (command line, scenario, DATA), 3 (a run failed),
#    4 (output); nothing on stdout, a message naming the culprit.
run none 2 replay "$here/exact.ini"
has none.err 'no DATA file given'
empty none.out
run noscen 2 replay
has noscen.err 'no SCENARIO given'
run unknown 2 replay --frobnicate "$here/exact.ini" "$tmp/rec.csv"
has unknown.err "unknown option '--frobnicate'"
run h0 2 replay --horizon 0.1,0 "$here/exact.ini" "$tmp/rec.csv"
has h0.err 'needs numbers > 0'
run hx 2 replay --horizon 0x10 "$here/exact.ini" "$tmp/rec.csv"
has hx.err "0x10"
empty hx.out
run missing 2 replay "$here/exact.ini" "$tmp/nope.csv"
has missing.err 'nope.csv'
empty missing.out
head -10 "$tmp/rec.csv" >"$tmp/short.csv"
run short 2 replay "$here/exact.ini" "$tmp/short.csv"
has short.err 'short.csv'
empty short.out
printf '[model]\nalpha = 1\n' >"$tmp/bad.ini"
run badscen 2 replay "$tmp/bad.ini" "$tmp/rec.csv"
has badscen.err 'bad.ini'
empty badscen.out
run twostdin 2 replay - - <"$tmp/rec.csv"
has twostdin.err 'more than once'
run samename 2 replay -o "$tmp/out" "$here/exact.ini" "$tmp/rec.csv" "$tmp/out/../rec.csv"
has samename.err 'would both be written'
run nodir 4 replay -o "$tmp/no/such" "$here/exact.ini" "$tmp/rec.csv"
has nodir.err 'no/such'
empty nodir.out
if [ -w /dev/full ]; then
    "$bin" replay "$here/exact.ini" "$tmp/rec.csv" >/dev/full 2>"$tmp/full.err"
    [ $? -eq 4 ] || fail "full: exit status is not 4"
    has full.err 'No space left on device'
fi
run help 0 replay --help
has help.out 'Usage: furuta-sim replay'

finish replay
