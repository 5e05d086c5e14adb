#!/usr/bin/env bash
# A sweep of tools/sweep as a Slurm job array: each array task does some of
# the prepared runs (by default one; RUNS_PER_TASK=K packs K runs into each
# task, for sweeps larger than the cluster's MaxArraySize). Submit from the
# repository's root, on a file system that the compute nodes share:
#
#   n=$(tools/sweep SCENARIO --grid KEY=V1,V2,... -o OUTDIR --prepare)
#   job=$(sbatch --parsable --array=1-"$n" tools/sweep.d/slurm-array.sbatch OUTDIR)
#   sbatch --dependency=afterany:"$job" --wrap "tools/sweep --summarize OUTDIR"
#
# With RUNS_PER_TASK=K: --array=1-$(( (n + K - 1) / K )) and
# --export=ALL,RUNS_PER_TASK=K. Every node needs bash, awk and the libraries
# the built furuta-sim links to (Debian: libsundials-dev, or its runtime
# packages libsundials-cvode6 and libsundials-nvecserial6); GNU parallel is
# not needed on the cluster. Adjust the resources below to the site.
#SBATCH --job-name=furuta-sweep
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --mem=1G
#SBATCH --time=01:00:00
#SBATCH --output=furuta-sweep-%A_%a.out
set -euo pipefail

outdir=${1:?usage: sbatch --array=1-N slurm-array.sbatch OUTDIR}
task=${SLURM_ARRAY_TASK_ID:?not a Slurm array task (sbatch --array=1-N)}
per=${RUNS_PER_TASK:-1}
# sbatch runs a copy of this script: tools/sweep is found in the sweep's
# record (or $SWEEP), which also says the simulator and the scenario.
sweep=
# shellcheck source=/dev/null
. "$outdir/.sweep/conf"
sweep=${SWEEP:-$sweep}
n=$(wc -l <"$outdir/.sweep/runs.tsv")

first=$(( (task - 1) * per + 1 ))
last=$(( task * per < n ? task * per : n ))
[ "$first" -le "$n" ] || exit 0
mapfile -t runs < <(seq "$first" "$last")
exec "$sweep" --run "$outdir" "${runs[@]}"
