#!/bin/sh
# The two QUBE-Servo 2 presets against their published values: the lumped
# parameters furuta-sim derives (describe) against the formulas in their
# comments, computed here by awk from the published masses and lengths;
# describe's round trip; and the spinning equilibrium of Quanser's workbook
# model (beta_s = m_p L_p^2/4) at 20 rad/s against eq. (26),
# cos(theta0) = -delta / (beta_s phidot^2) = -2 g / (L_p phidot^2).
# Usage: presets.sh FURUTA_SIM SCENARIO_DIR
set -u
bin=$1
scen=$2
. "${0%/*}/../check.sh"

# near NAME GOT WANT: |GOT - WANT| <= 1e-15 |WANT|
near() {
    awk -v n="$1" -v g="$2" -v w="$3" 'BEGIN {
        d = g - w; if (d < 0) d = -d; a = w < 0 ? -w : w
        if (!(d <= 1e-15 * a)) { printf "%s = %.17g, want %.17g\n", n, g, w; exit 1 }
    }' || fail "$4: $1"
}

# the value of KEY in describe's output (a key or a "# key = " comment)
value() {
    sed -n "s/^#\{0,1\} *$2 = //p" "$tmp/$1.out" | head -n 1
}

published='m_r = 0.095; L_r = 0.085; m_p = 0.024; L_p = 0.129; g = 9.81'

for preset in qube-servo2 qube-servo2-quanser; do
    run "$preset" 0 describe "$scen/$preset.ini"
    "$bin" "$scen/$preset.ini" >"$tmp/plain.csv" 2>/dev/null \
        || fail "$preset: the run fails"
    "$bin" - <"$tmp/$preset.out" >"$tmp/again.csv" 2>/dev/null \
        || fail "$preset: describe's output is not accepted"
    cmp -s "$tmp/plain.csv" "$tmp/again.csv" \
        || fail "$preset: describe's output gives a different run"
done

# rigid body: J_arm = m_r L_r^2/3 + J_m + J_h, l_cm = L_p/2,
# J_px = J_py = m_p L_p^2/12, J_pz = 0
want=$(awk "BEGIN { $published; J_arm = m_r * L_r^2 / 3 + 4.0e-6 + 0.6e-6
    J = m_p * L_p^2 / 12; l = L_p / 2
    printf \"%.17g %.17g %.17g %.17g %.17g\", J_arm + m_p * L_r^2, J + m_p * l^2,
        J + m_p * l^2, m_p * L_r * l, m_p * g * l }")
set -- $want
for k in alpha beta beta_s gamma delta; do
    near "$k" "$(value qube-servo2 "$k")" "$1" qube-servo2
    shift
done

# Quanser's workbook
want=$(awk "BEGIN { $published; J_r = m_r * L_r^2 / 12; J_p = m_p * L_p^2 / 12
    printf \"%.17g %.17g %.17g %.17g %.17g\", J_r + m_p * L_r^2,
        J_p + m_p * L_p^2 / 4, m_p * L_p^2 / 4, m_p * L_p * L_r / 2,
        m_p * g * L_p / 2 }")
set -- $want
for k in alpha beta beta_s gamma delta; do
    near "$k" "$(value qube-servo2-quanser "$k")" "$1" qube-servo2-quanser
    shift
done
has qube-servo2-quanser.out "^b_theta = 0.00050000000000000001"
has qube-servo2-quanser.out "^tau_v = 0.0015"

# eq. (26) with beta_s: theta0 = pi - arccos(2 g / (L_p 400)); with beta
# instead of beta_s it would be pi - arccos(3 g / (2 L_p 400))
run spin 0 equilibria --phidot 20 "$scen/qube-servo2-quanser.ini"
got=$(sed -n 's/^20,\([0-9.e+-]*\),spinning$/\1/p' "$tmp/spin.out" | head -n 1)
awk -v t="$got" 'BEGIN { c = -2 * 9.81 / (0.129 * 400); d = cos(t) - c
    if (d < 0) d = -d; if (!(d <= 1e-14)) { printf "cos = %.17g, want %.17g\n", cos(t), c; exit 1 } }' \
    || fail "spinning equilibrium of the Quanser preset: theta0 = $got"

finish presets
