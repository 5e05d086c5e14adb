#!/bin/sh
# The analysis subcommands through the built binary: help, the output
# formats parse (every number finite, the documented sections, keys and row
# counts), the figures in them (equilibria of eq. (26), the Jacobian check,
# the closed-loop eigenvalues at the requested poles), the [input] section of
# `gains` pasted into a scenario loads and gives the same gains, stdin, and
# misuse: exit status 2 with a message on stderr and nothing on stdout.
# Usage: run.sh FURUTA_SIM DIR   (DIR holds lund.ini)
set -u
bin=$1
dir=$2
sc=$dir/lund.ini
. "${0%/*}/../check.sh"

# value FILE KEY: the value of "KEY = VALUE" (INI) or "# KEY = VALUE"
value() { sed -n "s/^\(# \)\{0,1\}$2 = //p" "$tmp/$1" | head -n 1; }

# below FILE KEY BOUND: the number under KEY is finite and below BOUND
below() {
    v=$(value "$1" "$2")
    awk -v v="$v" -v b="$3" 'BEGIN { exit !(v != "" && v + 0 == v && v < b && v > -1e308) }' \
        || fail "$1: $2 = '$v', want < $3"
}

# numbers FILE: every value after " = " is a list of finite numbers, except
# the keys that hold words
numbers() {
    awk -F ' = ' '
        !/^(# )?[A-Za-z0-9_.]+ = / { next }
        { key = $1; sub(/^# /, "", key) }
        key ~ /^(about|type|kind|method|discrete.below_1_percent)$/ { next }
        {
            n = split($2, v, ", ")
            for (i = 1; i <= n; i++)
                if (v[i] !~ /^-?[0-9]+(\.[0-9]+)?(e[-+][0-9]+)?$/) {
                    print FILENAME ": not a number: " $0; bad = 1
                }
        }
        END { exit bad }' "$tmp/$1" >&2 || fail "$1 has a value that is not a number"
}

# ---- help -----------------------------------------------------------------
for c in equilibria linearize gains; do
    run "help_$c" 0 "$c" --help
    has "help_$c.out" "Usage: furuta-sim $c"
    has "help_$c.out" "Exit status"
    empty "help_$c.err"
done
run mainhelp 0 --help
has mainhelp.out "equilibria|linearize|gains"

# ---- equilibria --------------------------------------------------------------
run eq0 0 equilibria "$sc"
[ "$(cat "$tmp/eq0.out")" = "phidot,theta,kind
0,3.1415926535897931,hanging
0,0,upright" ] || fail "equilibria at rest: $(cat "$tmp/eq0.out")"
empty eq0.err

# 6 rad/s > sqrt(delta/beta) = 5.0127: the spinning pair; theta0 from eq. (26)
run eq6 0 equilibria --phidot 6 "$sc"
[ "$(wc -l <"$tmp/eq6.out")" -eq 5 ] || fail "equilibria at 6 rad/s: $(wc -l <"$tmp/eq6.out") lines, want 5"
awk -F, 'NR == 1 { if ($0 != "phidot,theta,kind") bad = 1; next }
         NR == 4 { if ($3 != "spinning") bad = 1; t = $2 }
         NR == 5 { if ($3 != "spinning" || $2 != -t) bad = 1 }
         NR > 1 { if ($1 != 6) bad = 1 }
         END {
             # pi - acos(delta / (beta 36)) for the Lund rig
             want = 3.14159265358979 - atan2(sqrt(1 - r * r), r)
             if (t - want > 1e-12 || want - t > 1e-12) bad = 1
             exit bad
         }' r=0.6979761114797611 "$tmp/eq6.out" \
    || fail "equilibria at 6 rad/s: $(cat "$tmp/eq6.out")"
run eq5 0 equilibria --phidot -5 "$sc"
[ "$(wc -l <"$tmp/eq5.out")" -eq 3 ] || fail "equilibria at -5 rad/s (below the threshold): $(cat "$tmp/eq5.out")"

run eqini 0 equilibria --phidot -6 --format ini "$sc"
numbers eqini.out
has eqini.out "^\[equilibrium4\]$"
has eqini.out "^kind = spinning$"
below eqini.out count 5
sed -n 's/^residual = //p' "$tmp/eqini.out" | awk '{ r = $1 < 0 ? -$1 : $1; if (!(r < 1e-15)) bad = 1 } END { exit bad }' \
    || fail "equilibria: an eq. (25) residual is not below 1e-15"
v=$(value eqini.out spin_threshold)
awk -v v="$v" 'BEGIN { exit !(v > 5.01265 && v < 5.01275) }' || fail "spin_threshold = $v, want 5.0127"

# ---- linearize ---------------------------------------------------------------
run lin 0 linearize "$sc"
numbers lin.out
for s in linearization closed_form jacobian check; do
    has lin.out "^\[$s\]$"
done
has lin.out "^about = upright$"
has lin.out "friction and b_theta are not part of the linear model"
below lin.out max_rel_difference 1e-9
below lin.out eig_max_abs_difference 1e-8
below lin.out eig_analytic_max_abs_difference 1e-12
v=$(value lin.out omega)
awk -v v="$v" 'BEGIN { exit !(v > 6.924465 && v < 6.924475) }' || fail "omega = $v, want 6.92447"
[ "$(grep -c '^A\.row[1-4] = ' "$tmp/lin.out")" -eq 8 ] || fail "linearize: not 2 x 4 rows of A"
[ "$(grep -c '^B\.row[1-4] = [^,]*, [^,]*$' "$tmp/lin.out")" -eq 8 ] || fail "linearize: not 2 x 4 rows of B with 2 columns"
[ "$(grep -c '^eig[1-4] = ' "$tmp/lin.out")" -eq 8 ] || fail "linearize: not 2 x 4 eigenvalues"

# hanging: eigenvalues 0, 0, +-i omega
run linh 0 linearize --about hanging --format csv "$sc"
head -n 1 "$tmp/linh.out" | grep -qx 'source,quantity,row,col,value' || fail "linearize csv: wrong header"
[ "$(wc -l <"$tmp/linh.out")" -eq $((1 + 2 * (16 + 8 + 8) + 8)) ] || fail "linearize csv: $(wc -l <"$tmp/linh.out") lines"
awk -F, 'NR > 1 && (NF != 5 || $5 !~ /^-?[0-9]+(\.[0-9]+)?(e[-+][0-9]+)?$/) { bad = 1 }
         $1 == "closed_form" && $2 == "eig" && $4 == 2 { im[$3] = $5 }
         $1 == "closed_form" && $2 == "eig" && $4 == 1 { re = $5 < 0 ? -$5 : $5; if (re > 1e-12) bad = 1 }
         $1 == "check" && $2 == "max_rel_difference" { if (!($5 < 1e-9)) bad = 1 }
         END {
             n = 0
             for (k in im) if (im[k] > 6.92446 && im[k] < 6.92448) n++
             exit bad || n != 1
         }' "$tmp/linh.out" || fail "linearize hanging csv: $(grep 'eig\|check' "$tmp/linh.out")"

# stdin and --set
run linstdin 0 linearize - <"$sc"
sed 1d "$tmp/lin.out" >"$tmp/lin.body"
sed 1d "$tmp/linstdin.out" >"$tmp/linstdin.body"
cmp -s "$tmp/lin.body" "$tmp/linstdin.body" || fail "linearize from stdin differs"
run linset 0 linearize --set model.M=0.03 "$sc"
cmp -s "$tmp/lin.out" "$tmp/linset.out" && fail "--set model.M changed nothing"

# ---- gains -------------------------------------------------------------------
run gc 0 gains --about upright --omega1 8 --zeta1 0.7 --omega2 12 --zeta2 0.7 "$sc"
numbers gc.out
has gc.out "^\[input\]$"
has gc.out "^type = feedback$"
has gc.out "^about = upright$"
has gc.out "^period = 0$"
grep -q '^gains = [^,]*, [^,]*, [^,]*, [^,]*$' "$tmp/gc.out" || fail "gains: no 'gains = a, b, c, d' line"
below gc.out continuous.placed_max_rel_difference 1e-12
below gc.out continuous.eig_max_rel_error 1e-9
below gc.out continuous.charpoly_max_error 1e-12
grep -q '^# discrete' "$tmp/gc.out" && fail "gains without --period printed a discrete design"
[ "$(grep -c '^# continuous\.pole[1-4] = ' "$tmp/gc.out")" -eq 4 ] || fail "gains: not 4 poles"
[ "$(grep -c '^# continuous\.eig[1-4] = ' "$tmp/gc.out")" -eq 4 ] || fail "gains: not 4 eigenvalues"
# the [input] gains are eqs. (40) (the continuous ones)
[ "$(value gc.out gains)" = "$(value gc.out continuous.gains)" ] || fail "gains: [input] gains are not the continuous ones"

run gd 0 gains --about upright --omega1 8 --zeta1 0.7 --omega2 12 --zeta2 0.7 --period 0.001 "$sc"
numbers gd.out
has gd.out "^period = 0.001$"
[ "$(value gd.out gains)" = "$(value gd.out discrete.gains)" ] || fail "gains --period: [input] gains are not the discrete ones"
below gd.out discrete.eig_max_rel_error 1e-9
below gd.out discrete.charpoly_max_error 1e-9
# The design against 50-digit references made independently by
# tests/analysis/mp_reference.py (mpmath; its first case, test_analysis.c's
# mp_cases[0]): the continuous and the discrete gains, and the relative
# differences (ld - l) / |l|, their largest and the below_1_percent verdict
# computed here from the references. (The report's < 1 % does not hold for
# these poles: 1.39 %.)
lc='-6.4335645044445500784e-1 -1.8764563137963271062e-1 -2.2212444723873509812 -3.6973845906902227451e-1'
ld='-6.3440946104604819304e-1 -1.8535477782723658047e-1 -2.1958302302105863016 -3.6569781126656627324e-1'
awk -v lc="$lc" -v ld="$ld" -v gc="$(value gd.out continuous.gains)" \
    -v gd="$(value gd.out discrete.gains)" -v rd="$(value gd.out discrete.rel_difference)" \
    -v mx="$(value gd.out discrete.max_rel_difference)" -v below="$(value gd.out discrete.below_1_percent)" '
    function abs(x) { return x < 0 ? -x : x }
    function rel(got, want) { return abs(got - want) / abs(want) }
    BEGIN {
        if (split(lc, c, " ") != 4 || split(ld, z, " ") != 4 || split(gc, pc, ", ") != 4 \
            || split(gd, pd, ", ") != 4 || split(rd, pr, ", ") != 4) exit 1
        most = 0
        for (i = 1; i <= 4; i++) {
            if (!(rel(pc[i], c[i]) < 1e-12 && rel(pd[i], z[i]) < 1e-11)) bad = 1
            r = (z[i] - c[i]) / abs(c[i])
            if (!(rel(pr[i], r) < 1e-9)) bad = 1
            if (abs(r) > most) most = abs(r)
        }
        if (!(rel(mx, most) < 1e-9) || below != (most < 0.01 ? "yes" : "no")) bad = 1
        exit bad
    }' || fail "gains --period: not the 50-digit design: $(grep 'gains\|rel_difference\|below' "$tmp/gd.out")"
run gd2 0 gains --about upright --omega1 3 --zeta1 0.7 --omega2 5 --zeta2 0.7 --period 0.001 "$sc"
has gd2.out "^# discrete.below_1_percent = yes$"

run gh 0 gains --about hanging --omega1 5 --zeta1 0.5 --omega2 9 --zeta2 0.8 --period 0.01 "$sc"
numbers gh.out
has gh.out "^about = hanging$"
below gh.out continuous.eig_max_rel_error 1e-9
below gh.out discrete.eig_max_rel_error 1e-9

# the [input] section pasted into a scenario loads, with the same gains
for g in gc gd gh; do
    { sed -n '/^\[model\]/,/^$/p' "$sc"; cat "$tmp/$g.out"
      printf '[initial]\ntheta = 0.05\n[solver]\nt_end = 0.1\n[output]\ndt = 0.05\n'; } >"$tmp/$g.ini"
    run "${g}_describe" 0 describe "$tmp/$g.ini"
    [ "$(value "${g}_describe.out" gains)" = "$(value "$g.out" gains)" ] \
        || fail "$g: pasted gains read back as '$(value "${g}_describe.out" gains)'"
done

# With a [motor] (the QUBE-Servo 2 preset, in volts) the gains are in volts,
# back-EMF compensated: the --format ini section pasted in place of the
# preset's [input] (its swing-up) balances from theta = 0.2 rad; torque gains
# read as volts (before issue 15) are 200 times too weak and it falls.
qube=$dir/../../scenarios/qube-servo2.ini
gq="--about upright --omega1 18 --zeta1 0.7 --omega2 8 --zeta2 0.9"
run gq 0 gains $gq --format ini "$qube"
grep -q '^#' "$tmp/gq.out" && [ "$(grep -vc '^#' "$tmp/gq.out")" -eq 6 ] \
    || fail "gains --format ini: not a comment and the six lines of [input]: $(cat "$tmp/gq.out")"
has gq.out '^limit = 10$'
paste_input() {   # paste_input SECTION SCENARIO: SECTION instead of its [input]
    awk 'FNR == NR { s = s $0 "\n"; next }
         /^\[/ { inside = $0 == "[input]"; if (inside) printf "%s", s }
         !inside' "$1" "$2" | sed 's/^theta = 3.141592653589793$/theta = 0.2/'
}
paste_input "$tmp/gq.out" "$qube" >"$tmp/gq.ini"
grep -q '^theta = 0.2$' "$tmp/gq.ini" || fail "gq.ini: the initial theta not replaced"
run gq_run 0 "$tmp/gq.ini"
tail -n 1 "$tmp/gq_run.out" | awk -F, '{ a = $4 < 0 ? -$4 : $4; b = $2 < 0 ? -$2 : $2
    exit !($1 == 5 && a < 1e-6 && b < 1e-6) }' \
    || fail "the pasted volt gains do not balance the QUBE: $(tail -n 1 "$tmp/gq_run.out")"
# the torque law is among the comments, and L = (R_m/k_t) L_tau - (0, k_m, 0, 0)
run gqa 0 gains $gq "$qube"
echo "$(value gqa.out gains) $(value gqa.out continuous.gains)" | tr -d , | awk '{
    r = 8.4 / 0.042; want[1] = r * $5; want[2] = r * $6 - 0.042; want[3] = r * $7; want[4] = r * $8
    for (i = 1; i <= 4; i++) { d = $i - want[i]; if (d < 0) d = -d; if (d > 1e-12 * (want[i] < 0 ? -want[i] : want[i])) exit 1 } }' \
    || fail "gains with [motor]: volts are not (R_m/k_t) L_tau - k_m: $(grep gains "$tmp/gqa.out")"
has gqa.out '# motor.k_m = '
# the default output's [input] is the --format ini one
[ "$(sed -n '/^\[input\]/,/^limit/p' "$tmp/gqa.out")" = "$(sed -n '/^\[input\]/,$p' "$tmp/gq.out")" ] \
    || fail "gains: the default [input] differs from --format ini's"

# ---- misuse: exit 2, a message, nothing on stdout ------------------------------
g="--about upright --omega1 8 --zeta1 0.7 --omega2 12 --zeta2 0.7"
misuse() {
    name=$1 msg=$2
    shift 2
    run "$name" 2 "$@"
    empty "$name.out"
    has "$name.err" "$msg"
}
# shellcheck disable=SC2086
{
misuse e_unknown "unknown option '--frobnicate'" equilibria --frobnicate "$sc"
misuse e_noscen "no scenario given" linearize
misuse e_two "more than one scenario" equilibria "$sc" "$sc"
misuse e_phinum "--phidot 'abc'" equilibria --phidot abc "$sc"
misuse e_phihex "--phidot '0x10'" equilibria --phidot 0x10 "$sc"
misuse e_phinan "--phidot 'nan'" equilibria --phidot nan "$sc"
misuse e_phiinf "--phidot '1e400'" equilibria --phidot 1e400 "$sc"
misuse e_phiempty "--phidot ''" equilibria --phidot "" "$sc"
misuse e_phimiss "needs an argument" equilibria "$sc" --phidot
misuse e_phitwice "given twice" equilibria --phidot 1 --phidot 2 "$sc"
misuse e_format "--format must be csv or ini" equilibria --format json "$sc"
misuse e_about "--about must be upright or hanging" linearize --about sideways "$sc"
misuse e_aboutq "option '--about' does not go with equilibria" equilibria --about upright "$sc"
misuse e_phil "option '--phidot' does not go with linearize" linearize --phidot 1 "$sc"
misuse e_gformat "--format must be ini, not 'csv'" gains $g --format csv "$sc"
misuse e_gmotorperiod "with a \\[motor\\], --period is refused" gains $gq --period 0.002 "$qube"
misuse e_noabout "--about upright|hanging is required" gains --omega1 8 --zeta1 0.7 --omega2 12 --zeta2 0.7 "$sc"
misuse e_nozeta "--zeta2 is required" gains --about upright --omega1 8 --zeta1 0.7 --omega2 12 "$sc"
misuse e_omega0 "--omega1 needs a number > 0" gains --about upright --omega1 0 --zeta1 0.7 --omega2 12 --zeta2 0.7 "$sc"
misuse e_omeganeg "--omega2 needs a number > 0" gains --about upright --omega1 8 --zeta1 0.7 --omega2 -12 --zeta2 0.7 "$sc"
misuse e_zetaneg "--zeta1 needs a number >= 0" gains --about upright --omega1 8 --zeta1 -0.1 --omega2 12 --zeta2 0.7 "$sc"
misuse e_period0 "--period needs a number > 0" gains $g --period 0 "$sc"
misuse e_periodjunk "--period '1ms'" gains $g --period 1ms "$sc"
misuse e_set "--set model.l_p=-1: \[model\] l_p" linearize --set model.l_p=-1 "$sc"
misuse e_setarg "needs an argument" gains $g "$sc" --set
misuse e_missing "nonexistent.ini" equilibria "$dir/nonexistent.ini"
misuse e_ctrl "'1\\\\x1b\\[2J'" equilibria --phidot "$(printf '1\033[2J')" "$sc"
grep -q "$(printf '\033')" "$tmp/e_ctrl.err" && fail "an escape character reached stderr"
}
# a design the model cannot take: gamma = 0 (lumped)
printf '[model]\nalpha = 1\nbeta = 1\ngamma = 0\ndelta = 1\n[solver]\nt_end = 1\n[output]\ndt = 0.1\n' >"$tmp/nogamma.ini"
misuse e_gamma "gamma = 0" gains $g "$tmp/nogamma.ini"
# hanging, sampled at the pendulum's period 2 pi / omega: not controllable
misuse e_ctrb "not controllable" gains --about hanging --omega1 3 --zeta1 0.7 --omega2 5 --zeta2 0.7 \
    --period 0.907389258197837 "$sc"

# writing to a full device: exit 4
if [ -w /dev/full ]; then
    "$bin" linearize "$sc" >/dev/full 2>"$tmp/full.err"
    rc=$?
    [ "$rc" -eq 4 ] || fail "linearize >/dev/full: exit status $rc, want 4"
    has full.err "writing standard output: No space left on device"
fi

finish "analysis command-line"
