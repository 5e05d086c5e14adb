#!/bin/sh
# The multisine's limit on its extrema, computed before the run: more than
# 1e7 (2 f_max t_end, f_max the highest frequency) is refused at load
# time, status 2, `FILE:LINE: [input] frequencies up to ...` at the line of
# `frequencies`, nothing on stdout: 1000 Hz for 5001 s (1.0002e7) and
# 2e6 Hz for 3 s (1.2e7); --max-rows 1 makes a scenario that slips
# through fail at once, with another message. Written for a mutant of
# tools/mutants that survived: the product made 2 / f_max * t_end
# (scenario_load.c), which never refuses.
# Usage: multisine_limit.sh FURUTA_SIM DIR   (DIR holds multisine-limit.ini)
set -u
bin=$1
dir=$2
. "${0%/*}/../check.sh"

sc=$dir/multisine-limit.ini
run long 2 --max-rows 1 "$sc"
has long.err "multisine-limit.ini:11: \[input\] frequencies up to 1e+03 Hz with t_end = 5001: more than 1e+07 extrema to compute beforehand"
empty long.out
run fast 2 --max-rows 1 --set input.frequencies=1,2e6 --set solver.t_end=3 "$sc"
has fast.err "\[input\] frequencies up to 2e+06 Hz with t_end = 3: more than 1e+07 extrema"
empty fast.out
finish multisine-limit
