#!/bin/sh
# furuta-sim replay on a real recording: the QUBE-Servo 3 free oscillation
# (tests/data/qube3, MIT; arm locked, motor off, 250 Hz, 2048 counts).
# identify (the pendulum's equation alone, beta fixed at the published
# m_p L_p^2/3) gives delta and the pendulum joint's Coulomb friction; the
# scenario made from them must predict the measured decay clearly better
# than the published parameters do (delta = m_p g L_p/2, Tc_alpha).
# Then identify --refine (output error: the replayed trajectory's error
# minimised) must reproduce the decay's turning points within 2 counts over
# the 30 s of free motion, at most a third of the published parameters'.
#   usage: real.sh FURUTA_SIM SOURCE_ROOT
set -u
bin=$1 root=$2
. "$root/tests/check.sh"
rec=$root/tests/data/qube3/alpha_free_oscillation.csv
count=0.0030679615757712823   # 2 pi / 2048 rad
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


# The output-error refinement, with the viscous part free too.
# shellcheck disable=SC2086
run refine 0 identify --pendulum-only --fix beta=1.324e-4 \
    --fit tau_c_theta,b_theta,theta_offset --refine $trim "$rec"
rvalue() {   # KEY of the refined output, as value()
    awk -v k="$1" '$1 == k && $2 == "=" { print $3; exit }' "$tmp/refine.out"
}
delta=$(rvalue delta) tau_c=$(rvalue tau_c) tau_v=$(rvalue tau_v)
offset=$(awk '$2 == "theta_offset" && $3 == "=" { print $4; exit }' \
    "$tmp/refine.out")
[ -n "$delta" ] && [ -n "$tau_c" ] && [ -n "$tau_v" ] && [ -n "$offset" ] \
    || fail "identify --refine gave no delta, tau_c, tau_v or theta_offset"
has refine.out '^# refine.converged = '
has refine.out '^# refine.stderr.delta = '
# replayed against the log with the fitted offset applied, the true theta
# (--theta-offset; the published model against the same, and against the
# raw log)
scenario refined "$delta" "$tau_c"
awk -v v="$tau_v" '{ print } /^tau_c = / { print "tau_v = " v }' \
    "$tmp/refined.ini" >"$tmp/r.ini" && mv "$tmp/r.ini" "$tmp/refined.ini"
for s in refined published; do
    # shellcheck disable=SC2086
    # at the refinement's tolerances (identify --refine's rtol, atol)
    run "${s}_true" 0 replay $trim --theta-offset "$offset" \
        --set solver.rtol=1e-12 --set solver.atol=1e-14 "$tmp/$s.ini" "$rec"
done
# shellcheck disable=SC2086
run published_raw 0 replay $trim "$tmp/published.ini" "$rec"
# the summary's open line: rms_theta (6), tp_n (8), tp_max_theta (9)
ro=$(field refined_true.out open 6) rt=$(field refined_true.out open 9)
po=$(field published_true.out open 6) pt=$(field published_true.out open 9)
qt=$(field published_raw.out open 9) rn=$(field refined_true.out open 8)
echo "refined: delta $delta, tau_c $tau_c, tau_v $tau_v, offset $offset"
echo "refined open-loop RMS $ro rad, turning points max $rt rad ($rn)"
echo "published: RMS $po rad, turning points $pt rad ($qt on the raw log)"
# measured here: 0.00361 rad RMS against 0.0470; turning points within
# 1.56 counts (0.00479 rad) against 5.65 (0.0173) and 5.21 on the raw log
awk -v a="$rt" -v c="$count" 'BEGIN { exit !(a <= 2 * c) }' \
    || fail "refined: turning points $rt rad, more than 2 counts"
[ "$rn" -ge 100 ] || fail "refined: only $rn turning points compared"
ratio_below turning "$rt" "$pt" 0.34
ratio_below turning_raw "$rt" "$qt" 0.34
ratio_below refined_open "$ro" "$po" 0.1
ratio_below refined_vs_ls "$ro" "$fo" 0.5
# the per-recording figures identify printed agree with replay's (to the
# 9 digits replay prints)
r_after=$(awk '$2 == "refine.recording.1.tp_max_theta_after" { print $4 }' \
    "$tmp/refine.out")
awk -v a="$r_after" -v b="$rt" 'BEGIN { d = (a - b) / b; exit !(d * d <= 1e-16) }' \
    || fail "identify's tp_max_theta_after $r_after is not replay's $rt"

finish replay-real
