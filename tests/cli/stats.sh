#!/bin/sh
# The figures of --stats, not only their names (tests/cli/run.sh checks
# those): on tests/cli/small.ini (a stick-slip run with two events),
#  - steps > 0 and rhs_evals >= steps (CVODE evaluates the right-hand side
#    at least once a step), root_evals > 0 (there are root functions);
#  - rows is the number of CSV rows written, events the number of lines of
#    the --events file, t_reached the scenario's t_end (1);
#  - cpu_run_s is the run's CPU time: a finite number, > 0 and below the
#    whole process's (from times(1) around the run, generous: < 10 s);
#    cpu_per_rhs_us is 1e6 cpu_run_s / rhs_evals to the printed digits.
# Written for mutants of tools/mutants that no test killed (a NaN CPU
# time, a negated RHS count).
# Usage: stats.sh FURUTA_SIM DIR   (DIR holds small.ini)
set -u
bin=$1
dir=$2
. "${0%/*}/../check.sh"

run stats 0 --stats --events "$tmp/ev.csv" "$dir/small.ini"
rows=$(($(wc -l <"$tmp/stats.out") - 1))
events=$(($(wc -l <"$tmp/ev.csv") - 1))
[ "$events" -eq 2 ] || fail "small.ini has $events events, not 2"
awk -v rows="$rows" -v events="$events" '
    function num(name) {
        if (!(name in v)) { print "no " name; bad = 1; return 0 }
        if (v[name] !~ /^[0-9]+(\.[0-9]+)?$/) {
            print name " = " v[name] ": not a finite number >= 0"; bad = 1
        }
        return v[name] + 0
    }
    $2 == "=" { v[$1] = $3 }
    END {
        steps = num("steps"); rhs = num("rhs_evals"); roots = num("root_evals")
        cpu = num("cpu_run_s"); per = num("cpu_per_rhs_us")
        if (!(steps > 0)) { print "steps = " steps; bad = 1 }
        if (!(rhs >= steps)) { print "rhs_evals " rhs " < steps " steps; bad = 1 }
        if (!(roots > 0)) { print "root_evals = " roots; bad = 1 }
        if (num("rows") != rows) { print "rows = " v["rows"] ", CSV rows " rows; bad = 1 }
        if (num("events") != events) { print "events = " v["events"] ", --events lines " events; bad = 1 }
        if (v["t_reached"] != "1") { print "t_reached = " v["t_reached"]; bad = 1 }
        if (!(cpu > 0 && cpu < 10)) { print "cpu_run_s = " v["cpu_run_s"]; bad = 1 }
        want = 1e6 * cpu / rhs
        tol = 1e6 * 5e-7 / rhs + 5e-5
        d = per - want
        if (d < 0) d = -d
        if (!(d <= tol)) { print "cpu_per_rhs_us = " per ", want " want; bad = 1 }
        exit bad
    }' "$tmp/stats.err" >"$tmp/why" || fail "--stats figures: $(cat "$tmp/why")"
finish stats
