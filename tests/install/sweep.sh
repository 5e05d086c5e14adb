#!/usr/bin/env bash
# Test 'sweep' (suite tools): tools/sweep with the built binary, locally.
#  - a 2x2 grid gives 4 CSVs, each byte-identical to a direct furuta-sim
#    run with the same --set overrides, and a 5-line summary.csv with the
#    right overrides, status 0, the CSV's last row as final state, the
#    number of events and max |theta|;
#  - failing combinations (an invalid value: status 2; a solver failure:
#    status 3 with its .partial CSV) appear in the summary with their status
#    and message, the other runs go on, and the sweep exits 3;
#  - the same sweep prepared (--prepare) and run task by task through the
#    Slurm array script (SLURM_ARRAY_TASK_ID set by hand), then
#    --summarize, gives the same summary; and so does --sshloginfile with
#    this machine (':') only;
#  - bad command lines fail with status 2.
# tools/sweep installs GNU parallel itself when it is missing.
#
# Usage: sweep.sh SOURCE_DIR FURUTA_SIM
set -euo pipefail

src=$1 exe=$2
sweep=$src/tools/sweep
export FURUTA_SIM=$exe

fail=0
say() { printf '%s\n' "$*" >&2; }
bad() { say "FAIL: $*"; fail=1; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/furuta-sweep-test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
scenario=$src/scenarios/lund-release.ini

# field FILE ROW COLUMN: a cell of a CSV without quoted commas before it.
field() {
    awk -F, -v r="$2" -v name="$3" '
        NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        NR == r + 1 { print $(c[name]) }' "$1"
}

# --- a 2x2 grid -----------------------------------------------------------
status=0
"$sweep" "$scenario" --grid initial.theta=1.2,1.5 --grid friction.tau_s=0.012,0.02 \
    -j 2 -o "$tmp/grid" -- --set solver.t_end=1.5 2>"$tmp/err" || status=$?
[ "$status" -eq 0 ] || bad "2x2 sweep: status $status: $(cat "$tmp/err")"
csvs=$(find "$tmp/grid" -maxdepth 1 -name '*.csv' ! -name summary.csv | wc -l)
[ "$csvs" -eq 4 ] || bad "2x2 sweep: $csvs CSVs, not 4"
[ "$(wc -l <"$tmp/grid/summary.csv")" -eq 5 ] ||
    bad "2x2 sweep: summary.csv has $(wc -l <"$tmp/grid/summary.csv") lines, not 5"
head -n 1 "$tmp/grid/summary.csv" | grep -qx 'run,initial.theta,friction.tau_s,status,t,phi,phidot,theta,thetadot,events,max_abs_theta,max_abs_dtheta,csv,message' ||
    bad "2x2 sweep: header $(head -n 1 "$tmp/grid/summary.csv")"
row=0
for theta in 1.2 1.5; do
    for tau_s in 0.012 0.02; do
        row=$((row + 1))
        s=$tmp/grid/summary.csv
        [ "$(field "$s" $row initial.theta),$(field "$s" $row friction.tau_s)" = "$theta,$tau_s" ] ||
            bad "summary row $row: overrides $(sed -n "$((row + 1))p" "$s"), not $theta,$tau_s"
        [ "$(field "$s" $row status)" = 0 ] || bad "summary row $row: status $(field "$s" $row status)"
        csv=$tmp/grid/$(field "$s" $row csv)
        [ -f "$csv" ] || { bad "summary row $row: no CSV $csv"; continue; }
        case ${csv##*/} in
            *theta=$theta*tau_s=$tau_s.csv) ;;
            *) bad "CSV name ${csv##*/} does not say theta=$theta, tau_s=$tau_s" ;;
        esac
        "$exe" --set solver.t_end=1.5 --set initial.theta=$theta --set friction.tau_s=$tau_s \
            --events "$tmp/direct-events.csv" "$scenario" >"$tmp/direct.csv"
        cmp -s "$csv" "$tmp/direct.csv" ||
            bad "${csv##*/} differs from a direct run with the same overrides"
        last=$(tail -n 1 "$tmp/direct.csv" | cut -d, -f1-5)
        got=$(for c in t phi phidot theta thetadot; do field "$s" $row $c; done | paste -sd, -)
        [ "$got" = "$last" ] || bad "summary row $row: final state $got, not $last"
        [ "$(field "$s" $row events)" = $(($(wc -l <"$tmp/direct-events.csv") - 1)) ] ||
            bad "summary row $row: $(field "$s" $row events) events, not $(($(wc -l <"$tmp/direct-events.csv") - 1))"
        max=$(awk -F, 'NR > 1 { a = $4 < 0 ? -$4 : $4; if (a > m) m = a } END { printf "%.17g", m }' \
            "$tmp/direct.csv")
        [ "$(field "$s" $row max_abs_theta)" = "$max" ] ||
            bad "summary row $row: max_abs_theta $(field "$s" $row max_abs_theta), not $max"
        [ -z "$(field "$s" $row message)" ] || bad "summary row $row: a message for a good run"
    done
done

# --- failing combinations -------------------------------------------------
status=0
"$sweep" "$scenario" --grid friction.tau_s=0.005,0.015 --grid solver.max_steps=1,10000 \
    -o "$tmp/failing" -- --set solver.t_end=1 2>"$tmp/err" || status=$?
[ "$status" -eq 3 ] || bad "failing sweep: status $status, not 3: $(cat "$tmp/err")"
s=$tmp/failing/summary.csv
[ "$(wc -l <"$s")" -eq 5 ] || bad "failing sweep: $(wc -l <"$s") summary lines, not 5"
for row in 1 2; do   # tau_s = 0.005 is below tau_c: a bad scenario
    [ "$(field "$s" $row status)" = 2 ] || bad "tau_s=0.005 row $row: status $(field "$s" $row status), not 2"
    sed -n "$((row + 1))p" "$s" | grep -q 'tau_s = 0.005 is below tau_c' ||
        bad "tau_s=0.005 row $row: no message: $(sed -n "$((row + 1))p" "$s")"
done
[ "$(field "$s" 3 status)" = 3 ] || bad "max_steps=1: status $(field "$s" 3 status), not 3"
sed -n 4p "$s" | grep -q 'max_steps = 1' || bad "max_steps=1: no message: $(sed -n 4p "$s")"
partial=$(field "$s" 3 csv)
if [ ! -f "$tmp/failing/$partial" ] || [[ $partial != *.csv.partial ]]; then
    bad "max_steps=1: the summary does not name its .partial CSV ($partial)"
fi
if [ "$(field "$s" 4 status)" != 0 ] || [ "$(field "$s" 4 t)" != 1 ]; then
    bad "the good run among failing ones: $(sed -n 5p "$s")"
fi

# --- prepared, then as a Slurm array; and through --sshloginfile ------------
n=$("$sweep" "$scenario" --grid initial.theta=1.2,1.5 --grid friction.tau_s=0.012,0.02 \
    -o "$tmp/slurm" --prepare -- --set solver.t_end=1.5 2>"$tmp/err") ||
    bad "--prepare failed: $(cat "$tmp/err")"
[ "$n" = 4 ] || bad "--prepare printed '$n', not 4"
for task in 1 2; do   # two runs per task
    SLURM_ARRAY_TASK_ID=$task RUNS_PER_TASK=2 \
        bash "$src/tools/sweep.d/slurm-array.sbatch" "$tmp/slurm" 2>>"$tmp/err" ||
        bad "slurm-array.sbatch task $task failed: $(cat "$tmp/err")"
done
"$sweep" --summarize "$tmp/slurm" 2>>"$tmp/err" || bad "--summarize failed: $(cat "$tmp/err")"
cmp -s "$tmp/slurm/summary.csv" "$tmp/grid/summary.csv" ||
    bad "the Slurm-array summary differs from the parallel one"

printf '# this machine only\n:\n' >"$tmp/hosts"
"$sweep" "$scenario" --grid initial.theta=1.2,1.5 --grid friction.tau_s=0.012,0.02 \
    --sshloginfile "$tmp/hosts" -o "$tmp/ssh" -- --set solver.t_end=1.5 2>"$tmp/err" ||
    bad "--sshloginfile sweep failed: $(cat "$tmp/err")"
cmp -s "$tmp/ssh/summary.csv" "$tmp/grid/summary.csv" ||
    bad "the --sshloginfile summary differs from the local one"

# a second sweep into the same directory replaces the first
"$sweep" "$scenario" --grid initial.theta=1.0 -o "$tmp/ssh" -- --set solver.t_end=1 \
    2>"$tmp/err" || bad "a sweep into a previous sweep's directory failed: $(cat "$tmp/err")"
[ "$(find "$tmp/ssh" -maxdepth 1 -name '*.csv' ! -name summary.csv | wc -l)" -eq 1 ] ||
    bad "the previous sweep's CSVs were not removed"

# --- bad command lines ------------------------------------------------------
mkdir "$tmp/full" && : >"$tmp/full/keep"
expect_usage() {   # MESSAGE ARGS...
    local msg=$1 status=0
    shift
    "$sweep" "$@" >/dev/null 2>"$tmp/err" || status=$?
    [ "$status" -eq 2 ] || bad "tools/sweep $*: status $status, not 2"
    grep -q -- "$msg" "$tmp/err" || bad "tools/sweep $*: no '$msg' in: $(cat "$tmp/err")"
}
expect_usage 'no --grid given' "$scenario"
expect_usage 'no scenario given' --grid initial.theta=1
expect_usage 'no such file' "$tmp/none.ini" --grid initial.theta=1
expect_usage 'KEY must be SECTION.KEY' "$scenario" --grid theta=1,2
expect_usage 'an empty value' "$scenario" --grid initial.theta=1,,2
expect_usage 'given twice' "$scenario" --grid initial.theta=1 --grid initial.theta=2
expect_usage 'not empty and not a sweep' "$scenario" --grid initial.theta=1 -o "$tmp/full"
expect_usage 'sets the outputs itself' "$scenario" --grid initial.theta=1 -o "$tmp/x" -- -o a.csv
[ -f "$tmp/full/keep" ] || bad "a refused sweep touched its -o directory"

[ "$fail" -eq 0 ] || exit 1
echo "sweep: grids, failures, Slurm array and sshlogin runs summarised"
