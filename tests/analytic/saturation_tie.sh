#!/bin/sh
# Saturation ties: a feedback controller u = -phi (gains 1, 0, 0, 0) whose
# run starts exactly at its limit, |u| = limit = 0.125, and moves inside
# the band (phi = 0.125 with phidot = -1: u rises from -limit; phi =
# -0.125 with phidot = 1: u falls from +limit). The controller is not
# saturated there: tau_u follows -phi on every row (to 1e-15) and stays
# within the limit, and no saturation event is reported. Written for a
# mutant of tools/mutants that survived: the low side's tie made
# saturated (`u < -limit` -> `u <= -limit` in control.c), which holds
# tau_u at -limit while u rises.
# Usage: saturation_tie.sh FURUTA_SIM SCENARIO
set -u
bin=$1
sc=$2
. "${0%/*}/../check.sh"

for case in "low 0.125 -1" "high -0.125 1"; do
    # shellcheck disable=SC2086  # split on purpose
    set -- $case
    run "$1" 0 --set initial.phi="$2" --set initial.phidot="$3" \
        --events "$tmp/$1.events" "$sc"
    empty "$1.err"
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
        {
            n++; phi = $col["phi"]; u = $col["tau_u"]
            d = u + phi; if (d < 0) d = -d
            if (d > 1e-15) { print "t = " $1 ": tau_u " u ", -phi " -phi; bad = 1; exit }
            if (u > 0.125 || u < -0.125) { print "t = " $1 ": tau_u " u " outside the limit"; bad = 1; exit }
        }
        END { if (!bad && n != 11) { print n " rows, not 11"; bad = 1 }; exit bad }' \
        "$tmp/$1.out" >"$tmp/why" || fail "$1 side: $(cat "$tmp/why")"
    [ "$(wc -l <"$tmp/$1.events")" -eq 1 ] || fail "$1 side: events $(cat "$tmp/$1.events")"
done
finish saturation-tie
