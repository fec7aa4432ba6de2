#!/bin/bash
# Bad input on the command line: each case exits with the README's code, its message names
# the key or option and the value, and a rejected run creates no file.
# Usage: errors.sh DYADSIM SCENARIO WORKDIR
set -u
dyadsim=$1 scenario=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
failures=0

# expect CODE TEXT... -- ARGS...: runs dyadsim ARGS with --out $work/out (when the command
# takes one), checks the exit code, that stderr holds every TEXT, and that a failed run
# left no $work/out.
expect() {
  local code=$1 texts=()
  shift
  while [ "$1" != "--" ]; do texts+=("$1"); shift; done
  shift
  rm -rf "$work/out"
  "$dyadsim" "$@" > "$work/stdout" 2> "$work/stderr"
  local rc=$? ok=1
  [ $rc -eq "$code" ] || { echo "FAIL rc $rc, expected $code: dyadsim ${*:0:8}"; ok=0; }
  for t in "${texts[@]}"; do
    grep -qF -- "$t" "$work/stderr" || { echo "FAIL no '$t' in the message of: dyadsim ${*:0:8}"; ok=0; }
  done
  if [ "$code" -ne 0 ] && [ "$code" -ne 3 ] && [ -e "$work/out" ]; then
    echo "FAIL a file was created by the rejected: dyadsim ${*:0:8}"; ok=0
  fi
  [ $ok -eq 1 ] || { sed 's/^/    /' "$work/stderr" | head -c 600; failures=$((failures + 1)); }
}
out="--out $work/out"
S="--scenario $scenario"

# Finite extremes that made ODE abort (rc 134), on the command line and in a file.
expect 2 "rig.object.mass = 1e+308" -- trial $S --set rig.object.mass=1e308 $out
expect 2 "rig.handle.sector_inertia = 1e+308" -- trial $S --set rig.handle.sector_inertia=1e308 $out
expect 2 "rig.handle.rotor_inertia = 1e+308" -- trial $S --set rig.handle.rotor_inertia=1e308 $out
printf 'rig:\n  object:\n    mass: 1e308\n' > "$work/heavy.yaml"
expect 2 "heavy.yaml: rig.object.mass = 1e+308" -- trial --scenario "$work/heavy.yaml" $out

# Saturation: reported as unstable, exit 3, trial.json but no data.
expect 3 "unstable" "rig.saturation_limit" -- trial $S --set coupling.pid.kd=1e6 --samples $out
[ -e "$work/out/events.csv" ] || [ -e "$work/out/samples.csv" ] && { echo "FAIL data written by a saturated run"; failures=$((failures + 1)); }
grep -q '"saturated": true' "$work/out/trial.json" || { echo "FAIL trial.json does not say saturated"; failures=$((failures + 1)); }
expect 3 "unstable" -- trial $S --set coupling.pid.kd=1e6 --samples --samples-format h5 $out
[ -e "$work/out/samples.h5" ] || [ -e "$work/out/samples.h5.partial" ] && { echo "FAIL samples.h5 written by a saturated run"; failures=$((failures + 1)); }
# samples.h5's compression: a level 0-9, and only for samples.h5.
expect 2 "--samples-gzip" "only with --samples --samples-format h5" -- trial $S --samples-gzip 1 $out
expect 2 "--samples-gzip" "10" -- trial $S --samples --samples-format h5 --samples-gzip 10 $out

# Silently accepted before.
expect 2 "--seed" "'-1'" -- trial $S --seed -1 $out
expect 2 "--seed" "18446744073709551616" -- trial $S --seed 18446744073709551616 $out
expect 2 "task.trial_duration" "1e+16" -- trial $S --set task.trial_duration=1e16 $out
expect 2 "rig.control_dt = 1e-12" -- trial $S --set rig.control_dt=1e-12 $out
expect 2 "rig.control_dt = 1e-05" -- trial $S --set rig.control_dt=1e-5 --set task.trial_duration=3600 $out
expect 2 "--dt" "'0'" -- task $S --dt 0 $out
expect 2 "--dt" "1e-9" -- task $S --dt 1e-9 $out
expect 2 "--dt 0.0001" "rows" -- task $S --dt 1e-4 --set task.trial_duration=3600 $out
expect 2 "--scenario" "expected a file name" -- trial --scenario "" $out
# robot takes the scenario options: a bad key is refused, a good one printed resolved.
expect 2 "robot.nope" -- robot $S --set robot.nope=1
expect 0 -- robot $S --set robot.force_threshold=0.45
grep -q "^robot.force_threshold  *0.45 " "$work/stdout" || { echo "FAIL robot --set not printed"; failures=$((failures + 1)); }
# A renamed key (scenarios/renamed_keys.h) names its new name wherever a key is read.
renamed="robot.force_threshold_N: renamed to robot.force_threshold"
expect 2 "--set robot.force_threshold_N=0.5: $renamed" -- trial $S --set robot.force_threshold_N=0.5 $out
printf 'robot:\n  force_threshold_N: 0.5\n' > "$work/old_keys.yaml"
expect 2 "old_keys.yaml: $renamed (line 2)" -- trial --scenario "$work/old_keys.yaml" $out
expect 2 "$renamed" -- sweep $S -n 1 --grid robot.force_threshold_N=0.5,0.9 $out
printf 'targets:\n  - {summary: /predictors/1C/accuracy, value: 0.9, scale: 0.1}\nparameters:\n  - {key: robot.lead_s, step: 0.1}\n' > "$work/old_targets.yaml"
expect 2 "parameters: robot.lead_s: renamed to robot.lead" -- calibrate $S --targets "$work/old_targets.yaml" $out
expect 2 "--evaluations" -- calibrate $S --evaluations 0 $out
expect 2 "--evaluations" -- calibrate $S --evaluations -5 $out
expect 2 "--replications" -- calibrate $S --replications 0 $out
expect 2 "--replications" -- batch $S -n 0 $out
expect 2 "--jobs" -- batch $S --jobs 0 $out
expect 2 "--replications" -- sweep $S -n 0 --grid robot.hold_time=0.1 $out
expect 2 "--fps" "'nan'" -- render $S --fps nan $out
expect 2 "--handle" -- render $S --handle 9 $out
expect 2 "--seed" "'-3'" -- probe --seed -3 $out

# Unclear before: usage errors exit 2, an unknown command is named, values are cut.
expect 2 "unknown command 'frobnicate'" "trial" "regress" -- frobnicate
expect 2 "the commands are" --
expect 2 "--bogus" -- trial $S --bogus $out
expect 2 "--condition" -- trial $S --condition HFP $out
expect 0 -- --help
expect 0 -- trial --help
expect 0 -- --version
# Every command's --help ends with an example (scenario's is issue 17's).
for c in probe task trial reproduce robot human render calibrate batch sweep merge regress; do
  "$dyadsim" $c --help > "$work/stdout" 2>&1
  { grep -q "^Example: dyadsim " "$work/stdout" && grep -q "dyadsim $c " "$work/stdout"; } || {
    echo "FAIL no example in dyadsim $c --help"; failures=$((failures + 1)); }
done
# render is dyadsim-render, the program beside dyadsim: a dyadsim without it says so, exit 2.
mkdir -p "$work/lone" && cp "$dyadsim" "$work/lone/dyadsim"
built=$dyadsim dyadsim="$work/lone/dyadsim"
expect 2 "dyadsim-render, which could not be started" -- render $S $out
dyadsim=$built
long=$(head -c 100000 /dev/zero | tr '\0' 7)
expect 2 "characters)" -- trial $S --set "task.x_max=x$long" $out
[ "$(wc -c < "$work/stderr")" -lt 1000 ] || { echo "FAIL a 100 kB value echoed whole"; failures=$((failures + 1)); }
expect 2 "characters)" -- trial $S --seed "$long" $out
[ "$(wc -c < "$work/stderr")" -lt 1000 ] || { echo "FAIL a 100 kB seed echoed whole"; failures=$((failures + 1)); }
printf '{"dyadsim_baseline": 1, "batch": {"replicat' > "$work/broken.json"
expect 2 "broken.json: not valid JSON" -- regress $S --baseline "$work/broken.json"

if [ $failures -ne 0 ]; then echo "$failures failure(s)"; exit 1; fi
echo "errors.sh: every case exits as documented"
