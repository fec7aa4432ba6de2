#!/bin/sh
# Faults: a command killed at each write phase (DYADSIM_FAULT_AT, apps/output_set.h), a full
# disk, an interrupted gnuplot, corrupted replications for resume and merge, two batches at
# once. Each checks the exit code, the message, and that nothing mixed or half-written is
# left. Usage: faults.sh MODE DYADSIM SCENARIO WORKDIR (exit 77: skipped)
set -eu
mode=$1 dyadsim=$2 scenario=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
cd "$work"

fail() { echo "FAIL ($mode): $*"; exit 1; }
# expect RC PATTERN CMD...: runs the command, checks its exit code and that stderr matches.
expect() {
  want=$1 pattern=$2
  shift 2
  rc=0
  "$@" > out.log 2> err.log || rc=$?
  [ "$rc" = "$want" ] || { cat err.log; fail "exit code $rc, not $want: $*"; }
  [ -z "$pattern" ] || grep -q -- "$pattern" err.log || { cat err.log; fail "no '$pattern' in the message of: $*"; }
}
run() { expect 0 "" "$dyadsim" "$@"; }
# A killed run exits by SIGKILL: 137 in the shell.
killed_at() { phase=$1; shift; expect 137 "" env DYADSIM_FAULT_AT="$phase" "$dyadsim" "$@"; }
# Nothing but the set itself: no staging folder, no half-written file under a final name.
clean() {
  for d in "$@"; do
    ls -d "$d".partial-* "$d".old-* 2> /dev/null && fail "staging left beside $d"
    find "$d" -name '*.partial*' | grep . && fail "partial files in $d"
  done
  return 0
}
# The folder matches its manifest, file for file (no file more, none missing).
whole() {
  listed=$(sed -n 's/^    "\(.*\)": {$/\1/p' "$1/manifest.json" | sort)
  present=$(cd "$1" && find . -type f ! -name manifest.json | sed 's|^\./||' | sort)
  [ "$listed" = "$present" ] || fail "$1: files differ from its manifest: [$present] vs [$listed]"
}
# Waits until process $1 is stopped (by a DYADSIM_FAULT_AT=...:stop hook).
stopped() {
  i=0
  while [ "$(cut -d' ' -f3 /proc/$1/stat 2> /dev/null)" != T ] && [ $i -lt 600 ]; do sleep 0.05; i=$((i + 1)); done
}
# (A batch's command line, which differs between the runs compared, is in its JSON: docs/data.md.)
same() { diff -r -I '^  "command_line": ' -I '^Run: `dyadsim ' "$1" "$2" > /dev/null || fail "$2 differs from $1"; }

trial() { "$dyadsim" trial --scenario "$scenario" "$@"; }
S="--scenario $scenario"

case $mode in
trial)
  run trial $S --samples --out t
  cp -r t t.before
  # Killed at each phase of a rerun that writes no samples: the old set stays whole.
  for phase in trial.samples trial.manifest trial.commit; do
    killed_at $phase trial $S --condition ALONE --out t
    same t.before t
  done
  run trial $S --condition ALONE --out t  # the rerun replaces the set whole and cleans up
  test ! -e t/samples.csv || fail "the earlier run's samples.csv survived"
  grep -q '"ALONE"' t/trial.json || fail "trial.json is not the rerun's"
  whole t && clean t
  # Another scenario, another command, or foreign files: refused, the folder untouched.
  cp -r t t.before2
  expect 2 "run of another scenario" "$dyadsim" trial $S --seed 2 --out t
  expect 2 'holds a `dyadsim trial` run, not a `dyadsim task` one' "$dyadsim" task $S --out t
  same t.before2 t
  mkdir foreign && touch foreign/notes.txt
  expect 2 "has no manifest.json" "$dyadsim" trial $S --out foreign
  # A diverged rerun replaces the set with its trial.json (exit 3): no samples beside it.
  expect 3 "diverged" "$dyadsim" trial $S --samples --set rig.divergence_speed=0.001 --out d
  test ! -e d/samples.csv && grep -q '"ok": false' d/trial.json || fail "diverged trial set"
  whole d && clean d
  echo "trial: killed at every phase, refused, diverged: one set each time" ;;
reproduce)
  run reproduce $S --jobs 2 --out r
  cp -r r r.before
  for phase in reproduce.plots reproduce.manifest reproduce.commit; do
    killed_at $phase reproduce $S --jobs 2 --out r
    same r.before r
  done
  run reproduce $S --jobs 2 --out r
  same r.before r && whole r && clean r
  # gnuplot interrupted or failing: the command stops the same way, and nothing is written.
  mkdir bin
  for sig in INT TERM; do
    printf '#!/bin/sh\nkill -%s $$\n' $sig > bin/gnuplot && chmod +x bin/gnuplot
    rc=0; PATH="$work/bin:$PATH" "$dyadsim" reproduce $S --out g > /dev/null 2>&1 || rc=$?
    want=130; [ $sig = TERM ] && want=143
    [ $rc = $want ] || fail "gnuplot killed by SIG$sig: exit code $rc, not $want"
  done
  printf '#!/bin/sh\nexit 1\n' > bin/gnuplot
  expect 2 "gnuplot failed on" env PATH="$work/bin:$PATH" "$dyadsim" reproduce $S --out g
  run reproduce $S --out g  # the rerun cleans what the interrupted ones left
  clean g
  # A batch folder is refused.
  run batch $S -n 1 --out b
  expect 2 "holds a batch" "$dyadsim" reproduce $S --out b
  test ! -e b/manifest.json || fail "reproduce wrote into a batch folder"
  echo "reproduce: killed at every phase, gnuplot interrupted and failing, batch folder refused" ;;
render)
  R="render $S --to 0.2 --fps 20 --size 96x64 --scale 1.5"
  run $R --out p
  cp -r p p.before
  for phase in render.frames render.manifest render.commit; do
    killed_at $phase $R --out p
    same p.before p
  done
  # Interrupted while frames are written: exit code 143, the old set whole, no frame or
  # .partial left in it; the rerun cleans up. (SIGTERM: a background job of a
  # non-interactive shell ignores SIGINT.)
  env DYADSIM_FAULT_AT=render.frames:stop "$dyadsim" $R --out p > /dev/null 2>&1 &
  pid=$!
  stopped $pid
  kill -TERM $pid && kill -CONT $pid
  rc=0; wait $pid || rc=$?
  [ $rc = 143 ] || fail "render interrupted by SIGTERM: exit code $rc, not 143"
  same p.before p
  run $R --from 0.1 --out p
  whole p && clean p
  test ! -e p/frame_000003.png || fail "an earlier run's frame survived"
  echo "render: killed at every phase; the rerun keeps no earlier frame" ;;
batch)
  run batch $S -n 2 --jobs 2 --out ref
  for phase in batch.replication replication.manifest replication.commit batch.aggregate; do
    killed_at $phase batch $S -n 2 --jobs 1 --out b_$phase
    test ! -e b_$phase/aggregate.json || fail "aggregate written by a killed batch"
    run batch $S -n 2 --jobs 1 --out b_$phase
    same ref b_$phase && clean b_$phase
  done
  # A smaller -n into a finished batch is refused; the aggregate is kept.
  cp ref/aggregate.json agg.before
  expect 2 "holds a batch of 2 replications; -n 1 would drop" "$dyadsim" batch $S -n 1 --out ref
  cmp agg.before ref/aggregate.json || fail "-n 1 changed the aggregate"
  # Divergence: exit 3 naming the trials, unless --keep-going, and then counted.
  V="--set rig.divergence_speed=0.001"
  expect 3 "trial(s) diverged and were not scored: d00-t1-HFOP" "$dyadsim" batch $S $V -n 2 --out dv
  expect 3 "trial(s) diverged.*robot could not be fitted" "$dyadsim" reproduce $S $V --out dvr
  test ! -e dvr || fail "reproduce stopped by divergence left a folder"
  expect 3 "diverged" "$dyadsim" batch $S $V --no-robot-fit -n 2 --out dv2
  test ! -e dv2/aggregate.json || fail "aggregate of diverged replications"
  run batch $S $V --no-robot-fit --keep-going -n 2 --out dv2
  grep -q "14 trial(s) in 2 replication(s) diverged" dv2/aggregate.md || fail "aggregate.md does not count the diverged trials"
  expect 3 "no baseline written" "$dyadsim" regress $S $V --no-robot-fit -n 2 --baseline base.json --update
  test ! -e base.json || fail "a baseline of diverged trials was written"
  echo "batch: killed at every phase and resumed identically; -n 1 refused; divergence exits 3" ;;
resume)
  run batch $S -n 2 --out ref
  cp -r ref b
  : > b/rep_0001/choices.csv
  run batch $S -n 2 --out b
  grep -q "rep_0001/choices.csv: truncated (0 of" err.log || fail "emptied choices.csv not named"
  same ref b
  head -c 100 ref/rep_0000/summary.json > b/rep_0000/summary.json
  run batch $S -n 2 --out b
  grep -q "rep_0000/summary.json: truncated (100 of" err.log || fail "truncated summary.json not named"
  same ref b
  sed -i 's/0/1/' b/rep_0001/summary.json
  run batch $S -n 2 --out b
  grep -q "rep_0001/summary.json: checksum mismatch" err.log || fail "altered summary.json not named"
  same ref b
  # What a killed run left (a staging folder of a gone process) is cleaned.
  mkdir b/rep_0001.partial-999999 && touch b/aggregate.json.partial
  run batch $S -n 2 --out b
  same ref b
  echo "resume: truncated, emptied and altered replications named and redone" ;;
merge)
  run batch $S -n 2 --out ref
  for i in 0 1; do run batch $S -n 2 --shard $i/2 --out s$i; done
  run merge --out m s0 s1
  same ref m
  cp -r m m.before
  head -c 50 s1/rep_0001/summary.json > s1/x && mv s1/x s1/rep_0001/summary.json
  expect 2 "s1/rep_0001/summary.json: truncated (50 of" "$dyadsim" merge --out m s0 s1
  same m.before m && clean m
  expect 2 "summary.json: truncated" "$dyadsim" merge --out m2 s0 s1
  test ! -e m2 || fail "a refused merge left a folder"
  run batch $S -n 2 --shard 1/2 --out s1  # the shard redoes its replication
  run merge --out m s0 s1
  same ref m && clean m
  echo "merge: a corrupted shard refused, nothing half-merged; merged again whole" ;;
lock)
  run batch $S -n 2 --out ref
  DYADSIM_FAULT_AT=batch.replication:stop "$dyadsim" batch $S -n 2 --jobs 1 --out b > /dev/null 2>&1 &
  pid=$!
  stopped $pid
  expect 4 "in use by another dyadsim process (pid $pid)" "$dyadsim" batch $S -n 2 --out b
  kill -9 $pid
  wait $pid 2> /dev/null || true
  run batch $S -n 2 --out b  # the lock died with its holder; the stale staging is cleaned
  same ref b && clean b
  echo "lock: a second batch names the holder's pid and exits 4" ;;
disk)
  mkdir disk
  if ! mount -t tmpfs -o size=256k tmpfs disk 2> /dev/null; then
    echo "SKIP: cannot mount a tmpfs (needs root): the full-disk case is not tested"
    exit 77
  fi
  trap 'umount "$work/disk"' EXIT
  run trial $S --out disk/t
  cp -r disk/t t.before
  expect 2 "" "$dyadsim" trial $S --samples --out disk/t  # samples.csv does not fit
  grep -q "error while writing\|No space" err.log || { cat err.log; fail "no full-disk message"; }
  same t.before disk/t && clean disk/t
  # samples.h5 too: the system's reason, no crash at exit (HDF5 1.10's handler, samples_h5.cpp).
  expect 2 "" "$dyadsim" trial $S --samples --samples-format h5 --out disk/t
  grep -q "(HDF5).*No space left on device" err.log || { cat err.log; fail "no full-disk message for samples.h5"; }
  same t.before disk/t && clean disk/t
  expect 2 "" "$dyadsim" reproduce $S --out disk/r
  test ! -e disk/r || fail "a reproduce that did not fit left a folder"
  [ "$(ls -A disk | tr '\n' ' ')" = "t " ] || fail "disk holds $(ls -A disk)"
  echo "disk: a full disk fails the command (samples.csv, samples.h5, reproduce) and leaves the previous set whole" ;;
*) echo "unknown mode $mode"; exit 2 ;;
esac
