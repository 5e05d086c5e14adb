#!/bin/sh
# tools/bench case (d): a batch of 200 runs of d-batch.ini from a plain
# shell loop, as a user sweeping parameters would write it: 20 initial
# angles x 10 Coulomb levels, each run's CSV and --stats in OUTDIR.
#
#     d-batch.sh FURUTA_SIM SCENARIO OUTDIR
set -eu
exe=$1
scenario=$2
out=$3
i=0
for theta in $(seq -f '%.2f' 0.30 0.13 2.78); do          # 20 values
    for tau_c in $(seq -f '%.4f' 0.0050 0.0005 0.00951); do  # 10 values
        "$exe" --stats --set initial.theta="$theta" \
            --set friction.tau_c="$tau_c" "$scenario" \
            >"$out/run-$i.csv" 2>"$out/run-$i.stats"
        i=$((i + 1))
    done
done
