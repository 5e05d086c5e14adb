#!/bin/sh
# Runs furuta-sim on two scenarios that describe the same experiment in two
# ways and checks that the trajectories agree within the given tolerances.
#
#     cross-check.sh FURUTA_SIM CSVCMP SCENARIO_A SCENARIO_B OUTDIR [CSVCMP ARGS]
set -u

if [ "$#" -lt 5 ]; then
    echo "usage: $0 FURUTA_SIM CSVCMP SCENARIO_A SCENARIO_B OUTDIR [ARGS]" >&2
    exit 2
fi
sim=$1 csvcmp=$2 a=$3 b=$4 outdir=$5
shift 5
out_a=$outdir/cross-$(basename "$a" .ini).csv
out_b=$outdir/cross-$(basename "$b" .ini).csv

for pair in "$a:$out_a" "$b:$out_b"; do
    scenario=${pair%%:*} out=${pair#*:}
    "$sim" "$scenario" >"$out"
    status=$?
    if [ "$status" -ne 0 ]; then
        echo "FAIL: furuta-sim $scenario exited with status $status"
        exit 1
    fi
done
if ! "$csvcmp" "$@" "$out_a" "$out_b"; then
    echo "FAIL: $a and $b should give the same trajectory"
    exit 1
fi
