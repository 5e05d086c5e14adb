#!/bin/sh
# One regression test: run furuta-sim on a scenario and compare its CSV with
# the stored reference by csvcmp, with the options in TOLERANCES (lines not
# starting with '#'; see tests/regression/tolerances).
#
#     run-scenario.sh FURUTA_SIM CSVCMP TOLERANCES SCENARIO REFERENCE OUTPUT
#
# Runs from the repository root (meson's workdir), so SCENARIO and REFERENCE
# are the paths tools/regen-references uses. The run's CSV is kept at OUTPUT
# (in the build tree) to look at when the comparison fails. A scenario may
# have overrides/NAME.args (furuta-sim arguments, one a line, e.g. a shorter
# run) and overrides/NAME.csvcmp (csvcmp options added to TOLERANCES'),
# beside this script; tools/regen-references applies the same.
set -u

if [ "$#" -ne 6 ]; then
    echo "usage: $0 FURUTA_SIM CSVCMP TOLERANCES SCENARIO REFERENCE OUTPUT" >&2
    exit 2
fi
sim=$1 csvcmp=$2 tolerances=$3 scenario=$4 reference=$5 output=$6
name=$(basename "$scenario" .ini)
if ! options=$(grep -v '^#' "$tolerances"); then
    echo "FAIL: cannot read csvcmp options from $tolerances"
    exit 1
fi
overrides=$(dirname "$0")/overrides/$name
args=
[ -f "$overrides.args" ] && args=$(grep -v '^#' "$overrides.args")
[ -f "$overrides.csvcmp" ] && options="$options $(grep -v '^#' "$overrides.csvcmp")"

# $args is split into words on purpose (values hold no blanks)
# shellcheck disable=SC2086
"$sim" $args "$scenario" >"$output"
status=$?
if [ "$status" -ne 0 ]; then
    echo "FAIL: furuta-sim $scenario exited with status $status"
    exit 1
fi
if [ ! -f "$reference" ]; then
    echo "FAIL: $scenario has no reference $reference."
    echo "Create it (and review it) with: tools/regen-references $name"
    exit 1
fi
# $options is split into words on purpose: one option or value a word.
# shellcheck disable=SC2086
if ! "$csvcmp" $options "$reference" "$output"; then
    echo "FAIL: furuta-sim $scenario no longer matches $reference"
    echo "(this run's output: $output)."
    echo "If the change is intended, regenerate with: tools/regen-references $name"
    exit 1
fi
