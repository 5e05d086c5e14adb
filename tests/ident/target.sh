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
# Each swing decays (0.036 rad/s) to rest through the small amplitudes
# where the pendulum's Coulomb friction beats its viscous one (per cycle
# 4 tau_c A against pi b w A^2: below A = 0.3 rad), so tau_c_theta's
# standard error falls like 1/sqrt(swings): 2.2 % with 23, 2.0 % with 29.
# identify --min-speed 0.5 (the small swings' rows count) --eq-cutoff 5
# (at the default 3 Hz tau_c_theta's standard error is 4.5 %; at 12-15 Hz
# 2.8-3.2 %, but errors in variables then bias the inertias by 2 to 5
# standard errors).
#
# Measured, seeds 1-8 (SEEDS="1 2 ..." sh target.sh ...; the test runs 1
# and 2), error % / standard errors:
#   alpha    -0.03/-0.8 -0.05/-1.6 -0.06/-2.0 -0.03/-1.4 +0.01/+0.6 -0.09/-3.2 -0.04/-1.4 -0.01/-0.3
#   beta     -0.10/-2.0 -0.04/-0.9 -0.07/-1.5 -0.06/-1.4 -0.11/-2.5 -0.10/-2.0 -0.16/-2.8 -0.02/-0.5
#   beta_s   +0.00/+0.0 +0.04/+0.8 +0.01/+0.2 +0.03/+0.7 -0.04/-0.7 -0.02/-0.3 -0.06/-1.0 +0.07/+1.9
#   gamma    -0.06/-1.6 -0.07/-2.0 -0.08/-2.0 -0.05/-1.7 -0.06/-1.8 -0.15/-3.2 -0.12/-3.2 -0.01/-0.4
#   delta    -0.09/-1.6 -0.04/-0.9 -0.06/-1.2 -0.05/-1.3 -0.10/-2.1 -0.10/-2.0 -0.14/-2.3 +0.01/+0.2
#   tau_c    +0.17/+0.3 -0.29/-0.5 +0.15/+0.3 -0.21/-0.4 +0.49/+0.9 -0.38/-0.8 +0.11/+0.2 +0.19/+0.4
#   tau_v    +0.07/+0.4 -0.01/-0.1 -0.00/-0.0 -0.10/-0.7 -0.18/-1.1 +0.10/+0.6 +0.02/+0.1 -0.04/-0.3
#   b_theta  +0.12/+0.1 +0.22/+0.2 -0.50/-0.5 -0.49/-0.5 -0.54/-0.5 +0.62/+0.6 -0.48/-0.5 +1.26/+1.3
#   tau_c_theta +1.83/+0.9 +0.47/+0.2 +1.16/+0.6 +1.23/+0.6 -0.41/-0.2 +1.41/+0.7 -0.13/-0.1 -3.36/-1.6
# The target holds on seeds 1-5, not on 6 and 7 (gamma -0.15 and -0.12 %,
# 3.2 standard errors: gamma is low on 8 of 8 seeds, by 0.075 % on
# average against a reported noise bias of -0.03 %) nor on 8 (tau_c_theta
# -3.4 %, 1.6 standard errors: its standard error of 2 % is the 2 %
# itself; a count of theta is delta * 3.1e-3 = 4.7e-5 N m of gravity
# torque, the size of tau_c_theta). So this checks the target on fixed
# seeds; it is not a design that meets it on every seed.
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
    run "id$seed" 0 identify --min-speed 0.5 --eq-cutoff 5 --scenario "$d/d7.ini" \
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
