#!/bin/sh
# identify --refine (output error, src/ident_oe.c): a recording made by
# furuta-sim itself with known parameters, both joints at rest for 0.5 s (so
# that replay's measured initial state is exact) and then driven by a held
# +-6 mN m pseudo-random sequence; the refinement, started from the
# equation-error estimate (0.5 to 40 % off), must recover every parameter to
# 1e-6 relative. Then its bad uses and their exit statuses.
#   usage: refine.sh FURUTA_SIM SOURCE_ROOT
set -u
bin=$1 root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
. "$root/tests/check.sh"
command -v python3 >/dev/null || { echo "python3 missing: skipped"; exit 77; }

python3 - "$tmp/u.csv" <<'PY' || fail "writing the input table"
import sys
N, DT, state = 1501, 0.004, 0x2b
with open(sys.argv[1], "w") as f:
    f.write("t,tau_u\n")
    for k in range(N):
        if k * DT >= 0.5 and k % 20 == 0:   # a 7-bit LFSR, 20 samples a bit
            bit = ((state >> 6) ^ (state >> 5)) & 1
            state = ((state << 1) | bit) & 0x7F
        u = 0.0 if k * DT < 0.5 else (0.006 if state & 1 else -0.006)
        f.write("%.3f,%.17g\n" % (k * DT, u))
PY
cat >"$tmp/true.ini" <<EOT
[model]
alpha = 3.3e-4
beta = 1.3e-4
gamma = 1.2e-4
delta = 0.015
[friction]
model = coulomb
tau_c = 2e-3
tau_v = 5e-4
[pendulum_friction]
model = coulomb
tau_c = 5e-6
tau_v = 5e-6
[initial]
theta = 3.141592653589793
[input]
type = table
file = $tmp/u.csv
interpolation = hold
[solver]
t_end = 6
[output]
dt = 0.004
columns = t,phi,theta,tau_u
precision = 17
EOT
"$bin" "$tmp/true.ini" >"$tmp/rec.csv" || fail "simulating the recording"

run exact 0 identify --fit tau_c_theta,b_theta --refine "$tmp/rec.csv"
has exact.out '^# refine.converged = '
# the fragment's values in order: alpha beta gamma delta, the arm's tau_c
# tau_v, the pendulum's tau_c tau_v; and the starts (refine.start.P)
got=$(awk '$2 == "=" && $1 ~ /^(alpha|beta|gamma|delta|tau_c|tau_v)$/ \
    { printf "%s ", $3 }' "$tmp/exact.out")
start=$(awk '$2 ~ /^refine\.start\./ { printf "%s ", $4 }' "$tmp/exact.out")
truth="3.3e-4 1.3e-4 1.2e-4 0.015 2e-3 5e-4 5e-6 5e-6"
echo "refined: $got"
echo "started: $start"
awk -v g="$got" -v s="$start" -v w="$truth" 'BEGIN {
    n = split(g, G, " "); split(s, S, " "); split(w, W, " ")
    if (n != 8) { print "8 values expected, got " n; exit 1 }
    for (i = 1; i <= 8; i++) {
        e = (G[i] - W[i]) / W[i]; e = e < 0 ? -e : e
        e0 = (S[i] - W[i]) / W[i]; e0 = e0 < 0 ? -e0 : e0
        printf "  %s: relative error %.2g (start %.2g)\n", W[i], e, e0
        if (e > 1e-6) bad = 1
        if (e0 < 1e-3) started_close = 1
    }
    if (started_close) { print "a start within 1e-3: no test"; exit 1 }
    exit bad
}' || fail "refinement: not every parameter within 1e-6 of the truth"
rms=$(awk '$2 == "refine.rms_after" { print $4 }' "$tmp/exact.out")
awk -v r="$rms" 'BEGIN { exit !(r <= 1e-8) }' \
    || fail "refinement: RMS after $rms rad, not the solver's accuracy"

# Two recordings at once, the second a free swing with the arm locked (no
# phi column: simulated with the arm at rest, gamma's terms vanishing):
# the same parameters, to 1e-3 now, since that swing's measured initial
# state is the local fit's estimate (exact only for a start at rest).
sed -e 's/^gamma = .*/gamma = 0/' -e 's/^theta = .*/theta = 3.4415926535897931/' \
    -e 's/^type = table/type = none/' -e '/^file = /d' -e '/^interpolation/d' \
    -e 's/^columns = .*/columns = t,theta/' -e 's/^t_end = 6/t_end = 8/' \
    "$tmp/true.ini" >"$tmp/locked.ini"
"$bin" "$tmp/locked.ini" >"$tmp/locked.csv" || fail "simulating locked.ini"
run mixed 0 identify --fit tau_c_theta,b_theta --refine "$tmp/rec.csv" \
    "$tmp/locked.csv"
has mixed.out '^# refine.recording.2.theta_rms_after = '
got=$(awk '$2 == "=" && $1 ~ /^(alpha|beta|gamma|delta|tau_c|tau_v)$/ \
    { printf "%s ", $3 }' "$tmp/mixed.out")
echo "refined from both: $got"
awk -v g="$got" -v w="$truth" 'BEGIN {
    n = split(g, G, " "); split(w, W, " ")
    if (n != 8) exit 1
    for (i = 1; i <= 8; i++) {
        e = (G[i] - W[i]) / W[i]; e = e < 0 ? -e : e
        if (e > 1e-3) bad = 1
    }
    exit bad
}' || fail "mixed: not every parameter within 1e-3 of the truth"

# Bad uses: exit 2 for the command line and what cannot be simulated, 3
# when the refinement does not converge; stdout empty each time.
run iter1 3 identify --refine --refine-iterations 1 "$tmp/rec.csv"
empty iter1.out
has iter1.err 'no convergence in 1 iterations'
run twice 2 identify --refine --refine "$tmp/rec.csv"
has twice.err "option '--refine' given twice"
run alone 2 identify --refine-iterations 3 "$tmp/rec.csv"
has alone.err 'refine-iterations without --refine'
run frac 2 identify --refine --refine-iterations 1.5 "$tmp/rec.csv"
has frac.err 'whole number'
run zero 2 identify --refine --refine-iterations 0 "$tmp/rec.csv"
has zero.err 'refine-iterations'
run armmoves 2 identify --pendulum-only --fix beta=1.3e-4 --refine \
    "$tmp/rec.csv"
empty armmoves.out
has armmoves.err 'has a phi column, but with --pendulum-only'
# (nothing to refine, every parameter fixed, is tested on the library in
# test_oe.c: identify's least squares with no free parameter reads
# r->sv[-1] in src/ident.c's solve() first, a bug reported, not fixed here)

finish ident-refine
