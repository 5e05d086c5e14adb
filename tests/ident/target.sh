#!/bin/sh
# Issue 13's identification target on furuta-sim's own recordings of the
# rigid-body QUBE-Servo 2 preset (J_pz = 1e-5, so beta_s = beta - 1e-5):
# volts in through [motor], 2048-count encoders at 250 Hz, Coulomb +
# viscous friction on the arm (1.5e-3, 4e-4) and on the pendulum (5e-5,
# 2e-5). Per seed: two 120 s driven runs from hanging, held PRBS of +-7 V
# (each level 1 to 25 samples) and +-2 V (1 to 60 samples: slow arm
# motion, for the arm's Coulomb against its viscous friction), and 29
# free swings of 15 s with the arm held by stiction (tau_s = 100 N m: phi
# stays exactly 0, checked) from 0.7, 1.0, 1.5 rad and 26 amplitudes drawn
# in (0.1, 0.7) rad from hanging (31 files; identify takes at most 32).
# Each swing decays to rest through the small amplitudes where the
# pendulum's Coulomb friction beats its viscous one (per cycle 4 tau_c A
# against pi b w A^2: below A = 0.3 rad). identify --min-speed 0.5 (the
# small swings' rows count) --eq-cutoff 5 for the driven runs, and
# --swing-cutoff 5 --swing-eq-cutoff 1.5 for the swings, whose content
# lies far below the driven runs' (tau_c_theta's standard error 0.25 %,
# against 2 % at 15 and 5 Hz, where the differentiated encoder noise
# swamps the small swings).
#
# Measured, seeds 1-16 (SEEDS="1 2 ..." sh target.sh ...; ident-target runs
# 1 and 2, ident-target-seeds in suite 'slow' 3 to 16), error % and z (the
# error in reported standard errors) over the seeds:
#   param        mean %    sd %  mean z  rms z  max|z|  max|e| %  se %
#   alpha        -0.002   0.029   -0.04   1.08    1.87    0.05    0.028
#   beta         -0.018   0.038   -0.34   0.86    1.81    0.09    0.046
#   beta_s       -0.025   0.037   -0.45   0.85    1.80    0.09    0.050
#   gamma        -0.001   0.038   +0.03   1.02    1.86    0.07    0.037
#   delta        -0.023   0.038   -0.44   0.90    1.94    0.09    0.046
#   tau_c        -0.054   0.280   -0.10   0.53    0.96    0.57    0.53
#   tau_v        +0.016   0.091   +0.08   0.57    0.99    0.17    0.16
#   b_theta      +0.184   0.173   +0.79   1.04    2.19    0.68    0.24
#   tau_c_theta  -0.157   0.192   -0.64   1.00    2.43    0.54    0.25
# (the arm's friction's standard errors are about twice its errors'
# spread: conservative). Before the noise bias was subtracted, the
# integrals made exact to third order and the swings given their own
# cutoff, gamma was low on all seeds (mean -0.078 %, z -2.1), beta and
# delta by -0.08 and -0.07 %, and tau_c_theta's 2 % standard error let
# it miss 2 % on 2 of 16 seeds: 5 of 8 seeds held.
#
# Usage: target.sh FURUTA_SIM SOURCE_ROOT
set -u
bin=$1
root=$2
. "${0%/*}/../check.sh"

py=/usr/bin/python3
if ! "$py" -c 'import numpy' 2>/dev/null; then
    echo "SKIP: python3-numpy not installed (tools/test installs it)"
    exit 77
fi
preset=$root/scenarios/qube-servo2.ini

# model SECTION...: the preset's [model] with J_pz = 1e-5, then the rest
model() {
    sed -n '/^\[model\]/,/^\[initial\]/p' "$preset" \
        | sed '/^\[initial\]/d; s/^J_pz = 0$/J_pz = 1e-5/'
    printf '[pendulum_friction]\nmodel = coulomb\ntau_c = 5e-5\ntau_v = 2e-5\n'
}

# recordings SEED: $tmp/SEED/d7.csv, d2.csv (driven), f*.csv (free)
recordings() {
    d=$tmp/$1
    mkdir "$d" || return
    "$py" - "$d" "$1" <<'PY' || fail "the PRBS or the swings' amplitudes for seed $1"
import math
import sys
import numpy as np
d, seed = sys.argv[1], int(sys.argv[2])
rng = np.random.default_rng(seed)
h = 0.004
n = int(120 / h) + 1
for name, volts, hold in (("prbs7", 7.0, 25), ("prbs2", 2.0, 60)):
    u = np.empty(n)
    k = 0
    while k < n:
        s = int(rng.integers(1, hold + 1))
        u[k:k + s] = volts if rng.random() < 0.5 else -volts
        k += s
    with open(d + "/" + name + ".csv", "w") as f:
        f.write("t,u\n")
        for i in range(n):
            f.write("%.17g,%.17g\n" % (i * h, u[i]))
with open(d + "/theta0", "w") as f:
    for a in [0.7, 1.0, 1.5] + list(rng.uniform(0.1, 0.7, 26)):
        f.write("%.17g\n" % (math.pi - a))
PY
    for v in 7 2; do
        { model
          printf '[friction]\nmodel = coulomb\ntau_c = 1.5e-3\ntau_v = 4e-4\n'
          printf '[initial]\ntheta = 3.141592653589793\n'
          printf '[input]\ntype = table\nfile = prbs%s.csv\ninterpolation = hold\n' $v
          sed -n '/^\[motor\]/,/^u_max/p' "$preset"
          printf '[solver]\nt_end = 120\n[output]\ndt = 0.004\ncolumns = t,phi,theta,u\nencoder_counts = 2048\n'
        } >"$d/d$v.ini"
        run "$1.d$v" 0 "$d/d$v.ini"
        cp "$tmp/$1.d$v.out" "$d/d$v.csv"
    done
    i=0
    while read -r th; do
        i=$((i + 1))
        { model
          printf '[friction]\nmodel = stiction\ntau_c = 1.5e-3\ntau_s = 100\n'
          printf '[initial]\ntheta = %s\n' "$th"
          printf '[solver]\nt_end = 15\n[output]\ndt = 0.004\ncolumns = t,phi,theta\nencoder_counts = 2048\n'
        } >"$d/f$i.ini"
        run "$1.f$i" 0 "$d/f$i.ini"
        # the arm held exactly: phi is 0 in every row
        awk -F, 'NR > 1 && $2 != 0 { exit 1 }' "$tmp/$1.f$i.out" \
            || fail "seed $1 swing $i: the arm moved (phi != 0)"
        cut -d, -f1,3 "$tmp/$1.f$i.out" >"$d/f$i.csv"
    done <"$d/theta0"
    [ "$i" -eq 29 ] || fail "seed $1: $i free swings, want 29"
}

for seed in ${SEEDS:-1 2}; do
    recordings "$seed"
    d=$tmp/$seed
    # shellcheck disable=SC2046
    run "id$seed" 0 identify --min-speed 0.5 --eq-cutoff 5 --swing-cutoff 5 \
        --swing-eq-cutoff 1.5 --scenario "$d/d7.ini" \
        --fit beta_s,tau_c_theta,b_theta "$d/d7.csv" "$d/d2.csv" $(ls "$d"/f*.csv)
    has "id$seed.out" "^# recordings = 31$"
    "$bin" describe "$d/d7.ini" >"$tmp/describe$seed" || fail "describe seed $seed"
    # every parameter within 3 reported standard errors, and within 2 %
    # of the truth (the inertias from describe)
    awk -F ' = ' -v file="seed $seed" '
        BEGIN { w["tau_c"] = 1.5e-3; w["tau_v"] = 4e-4
                w["tau_c_theta"] = 5e-5; w["b_theta"] = 2e-5 }
        FNR == NR { if ($1 ~ /^# (alpha|beta|beta_s|gamma|delta)$/) w[substr($1, 3)] = $2; next }
        /^\[/ { sec = $0 }
        { line = $0; sub(/^# /, "", line); split(line, kv, " = ") }
        sec == "[pendulum_friction]" && kv[1] == "tau_c" { kv[1] = "tau_c_theta" }
        sec == "[pendulum_friction]" && kv[1] == "tau_v" { kv[1] = "b_theta" }
        (kv[1] in w) { got[kv[1]] = kv[2] }
        (kv[1] ~ /^stderr\./) { se[substr(kv[1], 8)] = kv[2] }
        END { for (k in w) {
                  if (!(k in got) || !(se[k] > 0)) { print file ": no " k " or its standard error"; bad = 1; continue }
                  e = (got[k] - w[k]) / w[k]; z = (got[k] - w[k]) / se[k]
                  printf "%s: %s %+.3f %% (%+.2f standard errors)\n", file, k, 100 * e, z
                  if (!(e < 0.02 && e > -0.02 && z < 3 && z > -3)) bad = 1 }
              exit bad }' "$tmp/describe$seed" "$tmp/id$seed.out" >"$tmp/id$seed.errors" \
        || fail "the target, seed $seed: $(cat "$tmp/id$seed.errors")"
    cat "$tmp/id$seed.errors"
done

finish "identify's target on the QUBE preset"
