#!/bin/sh
# Failure semantics and robustness of the built binary (issue: reliability):
# solver failures, NaN, write errors, signals, the row limit, streaming
# memory, and scenarios that provoke rapid mode switching, which must be
# resolved quickly with consistent modes.
# Usage: failures.sh FURUTA_SIM DIR   (DIR holds small.ini, hover.ini)
set -u
bin=$1
dir=$2
sc=$dir/small.ini
. "${0%/*}/../check.sh"

# every line but the header complete: as many fields as the header
complete_rows() {
    awk -F, 'NR == 1 { n = NF; next } NF != n { bad = 1 } END { exit bad }' "$1" \
        || fail "$1 has an incomplete row"
    [ "$(tail -c 1 "$1" | od -An -c | tr -d ' ')" = '\n' ] || fail "$1 does not end with a newline"
}

# check_modes CSV MODEL EPS: the mode column agrees with phidot in every row
# (default columns: phidot is field 3, mode field 8). Exact models: stuck
# means phidot == 0 exactly, slipping means phidot of that sign (up to the
# rounding of a row next to the event). karnopp: 0 inside the band.
check_modes() {
    awk -F, -v model="$2" -v eps="$3" '
        NR == 1 { next }
        {
            v = $3 + 0; m = $8 + 0; tol = 1e-9
            if (model == "exact") {
                if (m == 0 && v != 0) bad = bad "row " NR ": stuck, phidot " $3 "\n"
                if (m == 1 && v < -tol) bad = bad "row " NR ": forward, phidot " $3 "\n"
                if (m == -1 && v > tol) bad = bad "row " NR ": backward, phidot " $3 "\n"
            } else {
                a = v < 0 ? -v : v
                if (m == 0 && a > eps * (1 + 1e-6)) bad = bad "row " NR ": in band, phidot " $3 "\n"
                if (m == 1 && v < eps * (1 - 1e-6)) bad = bad "row " NR ": forward, phidot " $3 "\n"
                if (m == -1 && v > -eps * (1 - 1e-6)) bad = bad "row " NR ": backward, phidot " $3 "\n"
            }
        }
        END { if (bad != "") { printf "%s", substr(bad, 1, 600); exit 1 } }' "$1" \
        || fail "$1: mode column disagrees with phidot"
}

# --- solver failures -------------------------------------------------------
run maxsteps 3 --set solver.max_steps=1 "$sc"
has "maxsteps.err" "t = "
has "maxsteps.err" "mode "
has "maxsteps.err" "max_steps"
complete_rows "$tmp/maxsteps.out"

# a stiff case (tau_v = 100 N m s on the arm: a time constant of 3e-5 s)
# exhausts max_steps with Adams, whose message suggests BDF, which runs it
stiff="--set friction.tau_v=100 --set output.dt=1 --set solver.t_end=2"
run stiff_adams 3 $stiff --set solver.method=adams "$dir/../../scenarios/viscous-spin.ini"
has "stiff_adams.err" "max_steps = 10000"
has "stiff_adams.err" "method = bdf takes far fewer steps"
run stiff_bdf 0 $stiff --set solver.method=bdf "$dir/../../scenarios/viscous-spin.ini"
run maxsteps_bdf 3 --set solver.max_steps=1 --set solver.method=bdf "$sc"
has "maxsteps_bdf.err" "max_steps = 1 "
grep -q "method = bdf" "$tmp/maxsteps_bdf.err" && fail "maxsteps_bdf: BDF suggested to a BDF run"

run nan 3 --set initial.thetadot=1e200 "$sc"
has "nan.err" "NaN in the"
has "nan.err" "CV_"

run maxevents 3 --set solver.max_events=1 "$sc"
has "maxevents.err" "max_events = 1"

# -o on a solver failure: FILE.partial with the complete rows, no FILE
run partial 3 --set solver.max_steps=1 -o "$tmp/p.csv" --events "$tmp/pe.csv" "$sc"
[ -e "$tmp/p.csv" ] && fail "a failed run left p.csv"
[ -e "$tmp/p.csv.partial" ] || fail "a failed run left no p.csv.partial"
[ -e "$tmp/pe.csv.partial" ] || fail "a failed run left no pe.csv.partial"
complete_rows "$tmp/p.csv.partial"
[ -s "$tmp/partial.out" ] && fail "-o run wrote to stdout"

# --- write errors ----------------------------------------------------------
"$bin" "$sc" >&- 2>"$tmp/closed.err"
st=$?
[ "$st" -eq 4 ] || fail "closed stdout: exit status $st, want 4"
has "closed.err" "furuta-sim: writing standard output: Bad file descriptor"
run nodir 4 -o "$tmp/no/such/dir.csv" "$sc"
has "nodir.err" "cannot create"

# --- signals: stop at the next step, complete rows, time reported ---------
for sig in INT TERM; do
    "$bin" --set solver.t_end=100000 --set output.dt=0.001 -o "$tmp/sig.csv" "$sc" 2>"$tmp/sig.err" &
    pid=$!
    sleep 1
    kill -s "$sig" "$pid"
    wait "$pid"
    st=$?
    [ "$st" -eq 5 ] || fail "SIG$sig: exit status $st, want 5"
    has "sig.err" "interrupted at t = "
    has "sig.err" "SIG$sig"
    [ -e "$tmp/sig.csv" ] && fail "SIG$sig: an interrupted run left sig.csv"
    [ -s "$tmp/sig.csv.partial" ] || fail "SIG$sig: no sig.csv.partial"
    complete_rows "$tmp/sig.csv.partial"
    rm -f "$tmp/sig.csv.partial"
done

# --- the row limit ----------------------------------------------------------
run huge 2 --set solver.t_end=1e7 "$sc"
has "huge.err" "more than --max-rows"
[ -s "$tmp/huge.out" ] && fail "a refused run wrote to stdout"
run limit 2 --max-rows 100 "$sc"
run limitok 0 --max-rows 101 "$sc"
run nolimit 0 --max-rows 0 "$sc"
run badlimit 2 --max-rows -3 "$sc"

# --- streaming: peak memory does not grow with the number of rows --------
# (no pipe: a failed run leaves $tmp/rss.failed, which outlives the $(...))
rss() {
    if ! "$bin" --stats --set solver.t_end="$1" --set output.dt=1e-5 --set output.columns=t \
        --set solver.rtol=1e-8 "$dir/../../scenarios/free-swing.ini" >/dev/null 2>"$tmp/rss.err"; then
        cat "$tmp/rss.err" >>"$tmp/rss.failed"
        return
    fi
    sed -n 's/^peak_rss_kib = //p' "$tmp/rss.err"
}
# A single run's peak varies by +-100 KiB whatever the row count (where the
# loader and the libraries land), so five runs of each: the 1e7-row runs'
# least peak must not exceed the 1e4-row runs' greatest by more than 5 %.
# Memory that grew with the rows, even a byte a row, would add 10 MB.
least() { printf '%s\n' "$@" | sort -n | head -n 1; }
most() { printf '%s\n' "$@" | sort -n | tail -n 1; }
small_rss=$(most "$(rss 0.1)" "$(rss 0.1)" "$(rss 0.1)" "$(rss 0.1)" "$(rss 0.1)")   # 1e4 rows
big_rss=$(least "$(rss 100)" "$(rss 100)" "$(rss 100)" "$(rss 100)" "$(rss 100)")   # 1e7 rows
if [ -e "$tmp/rss.failed" ]; then
    fail "a --stats run for the peak RSS failed: $(head -c 400 "$tmp/rss.failed")"
elif [ -z "$small_rss" ] || [ -z "$big_rss" ]; then
    fail "no peak_rss_kib in --stats"
else
    echo "peak RSS: 1e4 rows at most $small_rss KiB, 1e7 rows at least $big_rss KiB"
    [ "$big_rss" -le $((small_rss + small_rss / 20)) ] \
        || fail "peak RSS grows with the rows: $small_rss KiB -> $big_rss KiB"
fi

# --- rapid switching is resolved, quickly, with consistent modes ---------
# coulomb (tau_s = tau_c) with a torque hovering at the threshold: exactly
# at it, just above, just below, and oscillating around it by 1e-9
for input in "constant value=0.01" "constant value=0.0100000000001" \
             "constant value=0.0099999999999" "sine offset=0.01 amplitude=1e-9 frequency=5"; do
    set -- $input
    type=$1
    shift
    args="--set input.type=$type"
    for kv in "$@"; do args="$args --set input.$kv"; done
    # shellcheck disable=SC2086
    run hover 0 $args --stats "$dir/hover.ini"
    check_modes "$tmp/hover.out" exact 0
    ev=$(sed -n 's/^events = //p' "$tmp/hover.err")
    [ "${ev:-99999}" -le 20 ] || fail "hovering torque ($input): $ev events"
done
# karnopp with a band far narrower than the solver's velocity noise
for eps in 1e-6 1e-10 1e-14; do
    run narrow 0 --set friction.model=karnopp --set friction.phidot_eps=$eps \
        --set solver.t_end=10 --stats "$sc"
    check_modes "$tmp/narrow.out" karnopp "$eps"
    ev=$(sed -n 's/^events = //p' "$tmp/narrow.err")
    [ "${ev:-99999}" -le 100 ] || fail "karnopp band $eps: $ev events"
done
# and the shipped scenarios
for f in lund-release:exact:0 lund-karnopp:karnopp:0.02 sine-stickslip:exact:0 \
         ramp-breakaway:exact:0; do
    name=${f%%:*} rest=${f#*:}
    run shipped 0 "$dir/../../scenarios/$name.ini"
    check_modes "$tmp/shipped.out" "${rest%%:*}" "${rest#*:}"
done

finish "failure-semantics"
