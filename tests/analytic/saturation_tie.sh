#!/bin/sh
# Saturation ties: a feedback controller u = -phi (gains 1, 0, 0, 0) whose
# run starts exactly at its limit, |u| = limit = 0.125.
# - Moving inside the band (phi = 0.125 with phidot = -1: u rises from
#   -limit; phi = -0.125 with phidot = 1: u falls from +limit), it is not
#   saturated: tau_u follows -phi on every row (to 1e-15) and stays within
#   the limit. Written for a mutant of tools/mutants that survived: the low
#   side's tie made saturated (`u < -limit` -> `u <= -limit` in
#   control.c), which holds tau_u at -limit while u rises.
# - Moving outwards (phi = 0.125 with phidot = 1: u falls from -limit, and
#   the mirror), it is saturated from the start: tau_u is the limit on
#   every row. Its root function is exactly 0 at t = 0, which CVODE
#   ignores; before the direction decided the tie, u ran past the limit
#   (tau_u = -0.12596 at 1 ms).
# Neither start reports an event: the saturation at t = 0 is part of the
# initial state, as a start beyond the limit is.
# - The same tie at a restart: a linear table input (RAMP, a second
#   scenario) whose value reaches the motor's u_max = 0.125 exactly at a
#   breakpoint, t = 0.5, where the solver restarts, and goes on rising
#   with a steeper slope. One saturate event at 0.5, and u is u_max from
#   there on, on every row (before: u followed the table to 0.25).
# Usage: saturation_tie.sh FURUTA_SIM SCENARIO RAMP
set -u
bin=$1
sc=$2
ramp=$3
. "${0%/*}/../check.sh"

# NAME PHI0 PHIDOT0 HELD: HELD is the tau_u every row must have, or
# "follow" for tau_u = -phi within the limit
for case in "low 0.125 -1 follow" "high -0.125 1 follow" \
            "low-out 0.125 1 -0.125" "high-out -0.125 -1 0.125"; do
    # shellcheck disable=SC2086  # split on purpose
    set -- $case
    run "$1" 0 --set initial.phi="$2" --set initial.phidot="$3" \
        --events "$tmp/$1.events" "$sc"
    empty "$1.err"
    awk -F, -v held="$4" 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
        {
            n++; phi = $col["phi"]; u = $col["tau_u"]
            if (held != "follow") {
                if (u != held) { print "t = " $1 ": tau_u " u ", not held at " held; bad = 1; exit }
                next
            }
            d = u + phi; if (d < 0) d = -d
            if (d > 1e-15) { print "t = " $1 ": tau_u " u ", -phi " -phi; bad = 1; exit }
            if (u > 0.125 || u < -0.125) { print "t = " $1 ": tau_u " u " outside the limit"; bad = 1; exit }
        }
        END { if (!bad && n != 11) { print n " rows, not 11"; bad = 1 }; exit bad }' \
        "$tmp/$1.out" >"$tmp/why" || fail "$1 side: $(cat "$tmp/why")"
    [ "$(wc -l <"$tmp/$1.events")" -eq 1 ] || fail "$1 side: events $(cat "$tmp/$1.events")"
done

run ramp 0 --events "$tmp/ramp.events" "$ramp"
empty ramp.err
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    {
        n++; t = $1; u = $col["u"]
        want = t < 0.5 ? t / 4 : 0.125
        if (u != want) { print "t = " t ": u " u ", want " want; bad = 1; exit }
    }
    END { if (!bad && n != 9) { print n " rows, not 9"; bad = 1 }; exit bad }' \
    "$tmp/ramp.out" >"$tmp/why" || fail "ramp: $(cat "$tmp/why")"
printf 't,from_mode,to_mode,cause\n0.5,1,1,saturate\n' >"$tmp/ramp.want"
cmp -s "$tmp/ramp.events" "$tmp/ramp.want" \
    || fail "ramp: events $(cat "$tmp/ramp.events"), want one saturate at 0.5"
finish saturation-tie
