#!/bin/sh
# Every way of running a batch ends in the same files, byte for byte: one process with 1 or
# 2 jobs, 3 shards merged, 2 MPI ranks, and a run killed with -9 then resumed; a sweep
# with 1 or 2 jobs; but for the lines that name the command line that wrote them (batch.json's
# and aggregate.json's "command_line", aggregate.md's and sweep.md's "Run:", and so the sizes and CRCs of a sweep's
# manifest), which differ by design. Also the exit codes of dyadsim regress. Usage: batch_paths.sh MODE DYADSIM SCENARIO WORKDIR
set -eu
mode=$1 dyadsim=$2 scenario=$3 work=$4
n=6
rm -rf "$work" && mkdir -p "$work"
run() { "$dyadsim" "$@" > /dev/null 2>> "$work/stderr.log"; }
reference() { run batch --scenario "$scenario" -n $n --jobs 2 --out "$work/reference"; }
differ() { diff -r -I '^  "command_line": ' -I '^Run: `dyadsim ' -I '^      "bytes": ' -I '^      "crc32": ' "$@"; }
same() {
  diff -r -I '^  "command_line": ' -I '^Run: `dyadsim ' "$work/reference" "$1" || exit 1
  echo "$mode: identical to the single-process batch but for the command line"
  grep -q '"command_line": "dyadsim batch ' "$work/reference/aggregate.json"  # provenance is there
}

case $mode in
jobs)
  reference
  run batch --scenario "$scenario" -n $n --jobs 1 --out "$work/one-job"
  same "$work/one-job" ;;
shards)
  reference
  for i in 0 1 2; do run batch --scenario "$scenario" -n $n --shard $i/3 --out "$work/shard$i"; done
  test ! -e "$work/shard0/aggregate.json"  # a shard writes no aggregate
  if run merge --out "$work/bad" "$work/shard0" "$work/shard2"; then echo "merge without shard 1 succeeded"; exit 1; fi
  run merge --out "$work/merged" "$work/shard0" "$work/shard1" "$work/shard2"
  same "$work/merged" ;;
mpi)
  reference
  # CI runs as root; --oversubscribe: a CI machine may have fewer cores than ranks.
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  mpirun --oversubscribe -np 2 "$dyadsim" batch --scenario "$scenario" -n $n --out "$work/mpi" > /dev/null 2>> "$work/stderr.log"
  same "$work/mpi" ;;
resume)
  reference
  "$dyadsim" batch --scenario "$scenario" -n $n --jobs 1 --out "$work/killed" > /dev/null 2>&1 &
  pid=$!
  i=0
  while [ ! -d "$work/killed/rep_0001" ] && [ $i -lt 600 ]; do sleep 0.05; i=$((i + 1)); done
  kill -9 $pid
  wait $pid || true
  test ! -e "$work/killed/aggregate.json"  # it was killed before the end
  run batch --scenario "$scenario" -n $n --jobs 1 --out "$work/killed"
  same "$work/killed"
  # A batch folder refuses another scenario's replications, or another batch kind's.
  if run batch --scenario "$scenario" --seed 99 -n $n --out "$work/killed"; then echo "mixed two scenarios"; exit 1; fi
  if run batch --scenario "$scenario" --scripted -n $n --out "$work/killed"; then echo "mixed scripted and model agents"; exit 1; fi
  if run batch --scenario "$scenario" --no-robot-fit -n $n --out "$work/killed"; then echo "mixed fitted and unfitted robots"; exit 1; fi
  if run batch --scenario "$scenario" -n $((n - 1)) --out "$work/killed"; then echo "a smaller -n dropped a replication"; exit 1; fi ;;
sweep)
  for j in 1 2; do
    run sweep --scenario "$scenario" --grid robot.force_threshold=0.5,0.9 --grid humans.start_mean.mean=0.6,0.7 -n 3 --jobs $j --out "$work/jobs$j"
  done
  differ "$work/jobs1" "$work/jobs2" || exit 1
  echo "sweep: identical for 1 and 2 jobs but for the command line" ;;
regress)
  run regress --scenario "$scenario" -n 3 --baseline "$work/baseline.json" --update
  run regress --scenario "$scenario" --baseline "$work/baseline.json"                     # same: 0
  rc=0; run regress --scenario "$scenario" --baseline "$work/baseline.json" --set robot.force_threshold=1.5 --allow-scenario-change || rc=$?
  test $rc = 1                                                                           # changed: 1
  # Another scenario is a change even where no figure moves (the divergence limit is far
  # above any speed here), with its keys listed; --allow-scenario-change compares figures.
  rc=0; out=$("$dyadsim" regress --scenario "$scenario" --baseline "$work/baseline.json" --set rig.divergence_speed=45 2>> "$work/stderr.log") || rc=$?
  test $rc = 1
  echo "$out" | grep -q "^  rig.divergence_speed"
  run regress --scenario "$scenario" --baseline "$work/baseline.json" --set rig.divergence_speed=45 --allow-scenario-change
  rc=0; run regress --scenario "$scenario" --baseline "$work/missing.json" || rc=$?
  test $rc = 2                                                                           # could not run: 2
  echo "regress: exit codes 0 / 1 / 2, a scenario change is a change" ;;
*) echo "unknown mode $mode"; exit 2 ;;
esac
