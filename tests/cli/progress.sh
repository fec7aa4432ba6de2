#!/bin/sh
# Progress lines go to stderr only: a run with --progress writes the same folder, byte for
# byte, and the same stdout as a run without it; with no terminal and no --progress there
# are none; with --progress, one per unit of work, the last "N/N done".
# Usage: progress.sh MODE DYADSIM SCENARIO WORKDIR (MODE: reproduce, sweep or calibrate).
set -eu
mode=$1 dyadsim=$2 scenario=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
case $mode in
reproduce) set -- reproduce --scenario "$scenario" -j 2 ;;
sweep) total=4; set -- sweep --scenario "$scenario" --grid robot.force_threshold=0.5,0.9 -n 2 -j 2 ;;
calibrate) total=3; set -- calibrate --scenario "$scenario" --targets "$(dirname "$scenario")/calibration/targets.yaml" \
                          --evaluations 3 --replications 1 -j 2 ;;
*) echo "unknown mode $mode"; exit 2 ;;
esac
# Both runs write to the same --out (it is in the command line that the outputs record):
# the first one's folder is moved aside.
"$dyadsim" "$@" --out "$work/out" > "$work/plain.stdout" 2> "$work/plain.stderr"
mv "$work/out" "$work/plain"
"$dyadsim" "$@" --progress --out "$work/out" > "$work/progress.stdout" 2> "$work/progress.stderr"
diff -r "$work/plain" "$work/out"
cmp "$work/plain.stdout" "$work/progress.stdout"
if grep -q ' done, .*/min, ETA' "$work/plain.stderr"; then echo "progress lines without --progress:"; cat "$work/plain.stderr"; exit 1; fi
# reproduce: one line per trial simulated ("dyadsim reproduce: 9 trials simulated, ...").
[ "$mode" = reproduce ] && total=$(sed -n 's/^dyadsim reproduce: \([0-9]*\) trials simulated.*/\1/p' "$work/progress.stderr")
lines=$(grep -c "^dyadsim $mode[^:]*: [0-9]*/$total done, " "$work/progress.stderr" || true)
last=$(grep "^dyadsim $mode[^:]*: [0-9]*/$total done, " "$work/progress.stderr" | tail -n 1)
if [ "$lines" != "$total" ] || ! echo "$last" | grep -q ": $total/$total done, "; then
  echo "expected $total progress lines ending in $total/$total done, got $lines:"; cat "$work/progress.stderr"; exit 1
fi
# calibrated.yaml says what produced it, in comments that the scenario loader skips.
if [ "$mode" = calibrate ]; then
  head -n 2 "$work/out/calibrated.yaml" | grep -q '^# dyadsim_version: dyadsim [0-9.]* (commit '
  head -n 2 "$work/out/calibrated.yaml" | grep -q '^# command_line: "dyadsim calibrate --scenario '
  "$dyadsim" scenario --scenario "$work/out/calibrated.yaml" --keys > /dev/null
fi
echo "$mode: $total progress lines on stderr (last: $last); the folder and stdout as without --progress"
