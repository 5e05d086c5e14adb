#!/bin/sh
# furuta-sim replay on a real recording: the QUBE-Servo 3 free oscillation
# (tests/data/qube3, MIT; arm locked, motor off, 250 Hz, 2048 counts).
# identify (the pendulum's equation alone, beta fixed at the published
# m_p L_p^2/3) gives delta and the pendulum joint's Coulomb friction; the
# scenario made from them must predict the measured decay clearly better
# than the published parameters do (delta = m_p g L_p/2, Tc_alpha).
#   usage: real.sh FURUTA_SIM SOURCE_ROOT
set -u
bin=$1 root=$2
. "$root/tests/check.sh"
rec=$root/tests/data/qube3/alpha_free_oscillation.csv
# the free motion: released at 11.004 s, at rest within a count after 41 s
trim="--trim-start 11.1 --trim-end 6.7"

# shellcheck disable=SC2086
run ident 0 identify --pendulum-only --fix beta=1.324e-4 \
    --fit tau_c_theta,theta_offset $trim "$rec"
value() {   # KEY of the identify output (the first "KEY = V" line)
    awk -v k="$1" '$1 == k && $2 == "=" { print $3; exit }' "$tmp/ident.out"
}
delta=$(value delta) tau_c=$(value tau_c)
[ -n "$delta" ] && [ -n "$tau_c" ] || fail "identify gave no delta or tau_c"

# The arm is locked: gamma = 0 decouples it, so the pendulum swings alone
# (alpha does not matter then). t_end is required, not used by replay.
scenario() {   # NAME DELTA TAU_C
    cat >"$tmp/$1.ini" <<EOT
[model]
alpha = 3.155e-4
beta = 1.324e-4
gamma = 0
delta = $2
[pendulum_friction]
model = coulomb
tau_c = $3
[input]
type = none
[solver]
t_end = 1
EOT
}
scenario fitted "$delta" "$tau_c"
scenario published 0.015099 6.1e-6   # 0.024 * 9.7807 * 0.12865 / 2

for s in fitted published; do
    # shellcheck disable=SC2086
    run "$s" 0 replay $trim --horizon 1 "$tmp/$s.ini" "$rec"
done
field() {   # FILE HORIZON COLUMN: the recording's line
    awk -F, -v h="$2" -v c="$3" 'NR > 1 && $1 != "all" && $2 == h { print $c }' \
        "$tmp/$1"
}
ratio_below() {   # WHAT A B LIMIT: A / B <= LIMIT
    awk -v a="$2" -v b="$3" -v l="$4" 'BEGIN { exit !(a / b <= l) }' \
        || fail "$1: $2 / $3 is above $4"
}
fo=$(field fitted.out open 6) po=$(field published.out open 6)
f1=$(field fitted.out 1 6) p1=$(field published.out 1 6)
echo "open-loop RMS theta error: fitted $fo rad, published $po rad"
echo "1 s ahead RMS theta error: fitted $f1 rad, published $p1 rad"
# measured here: 0.0131 against 0.0478 rad open loop (3.7x), 0.0037 against
# 0.0106 rad one second ahead (2.9x)
ratio_below open "$fo" "$po" 0.5
ratio_below ahead "$f1" "$p1" 0.5
# ... and in absolute terms, a few counts (one count is 0.00307 rad)
awk -v a="$fo" 'BEGIN { exit !(a <= 0.02) }' || fail "open loop: $fo rad RMS"

finish replay-real
