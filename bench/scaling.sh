#!/bin/sh
# Timed commands for what Google Benchmark cannot measure inside one process: a batch's
# scaling from 1 to 2 jobs (threads) and to 2 MPI ranks (processes), and the peak memory
# of a small and a 10x larger batch (bounded memory: they should be the same). All figures
# come from this run, so read them as ratios.
# Usage: bench/scaling.sh [DYADSIM] [REPLICATIONS] [SCENARIO]  (default: build/apps/dyadsim 4 scenarios/regress.yaml)
set -eu
dyadsim=${1:-build/apps/dyadsim}
n=${2:-4}
scenario=${3:-scenarios/regress.yaml}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
opt=""
[ -n "$scenario" ] && opt="--scenario $scenario"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

# wall seconds and peak RSS (KiB) of a command, from GNU time
timed() {
  /usr/bin/time -f "%e %M" -o "$work/t" "$@" > /dev/null 2>&1
  cat "$work/t"
}

set -- $(timed "$dyadsim" batch $opt -n "$n" --jobs 1 --out "$work/j1"); t1=$1
set -- $(timed "$dyadsim" batch $opt -n "$n" --jobs 2 --out "$work/j2"); t2=$1 m2=$2
diff -r "$work/j1" "$work/j2" > /dev/null || { echo "jobs 1 and 2 differ"; exit 1; }
echo "batch of $n replications: 1 job $t1 s, 2 jobs $t2 s: scaling $(awk "BEGIN { printf \"%.2f\", $t1 / $t2 }")x"
if command -v mpirun > /dev/null; then
  set -- $(timed mpirun --oversubscribe -np 2 "$dyadsim" batch $opt -n "$n" --out "$work/mpi"); tm=$1
  diff -r "$work/j1" "$work/mpi" > /dev/null || { echo "MPI differs"; exit 1; }
  echo "                 2 MPI ranks $tm s: scaling $(awk "BEGIN { printf \"%.2f\", $t1 / $tm }")x"
fi
big=$((n * 10))
set -- $(timed "$dyadsim" batch $opt -n "$big" --jobs 2 --out "$work/big"); tb=$1 mb=$2
echo "peak memory (2 jobs): $n replications $((m2 / 1024)) MiB, $big replications $((mb / 1024)) MiB ($tb s)"
