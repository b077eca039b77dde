#!/usr/bin/env bash
# Killing armfit_cli --subject at any moment leaves, for every file of its results folder,
# the previous complete result, a complete file of the new run, or nothing (docs/hardening.md).
# A reference run fills the folder; then KILLS runs into the same folder are
# each SIGKILLed at a moment spread over the run's duration (with jitter), and after each
# kill every file is checked: byte-identical to the reference, or complete by its kind
# (JSON parses, PNG ends in its IEND chunk, CSV has its header and ends in a newline,
# params.yaml reads back with armfit_cli simulate). Leftover temporaries must be clearly
# named (atomic writes: .NAME.tmp.PID.N; gnuplot figures: .NAME.PID.{png,gp,log}.tmp);
# a final complete run must remove the atomic writes' ones.
# Usage: kill_test.sh CLI SUBJECT WORK_DIR [KILLS]
set -u
cli=$1 subject=$2 work=$3 kills=${4:-20}
cmake=${CMAKE_COMMAND:-cmake}
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/.." && pwd)
rm -rf "$work"
mkdir -p "$work"
out=$work/out ref=$work/reference
fast="--no-surfaces"
"$cli" --help 2>/dev/null | grep -q -- '--no-diagnose' && fast="$fast --no-diagnose"

now() { date +%s.%N; }
t0=$(now)
"$cli" --subject "$subject" --out "$out" $fast > "$work/reference.log" 2>&1 ||
  { echo "reference run failed"; cat "$work/reference.log"; exit 1; }
duration=$(awk -v a="$(now)" -v b="$t0" 'BEGIN { print a - b }')
cp -a "$out" "$ref"
echo "reference run: $(printf '%.2f' "$duration") s, $(ls "$ref" | wc -l) files"

complete() {  # FILE: complete by its kind?
  local f=$1 name
  name=$(basename "$f")
  case "$name" in
    *.json) "$cmake" -DFILE="$f" -P "$here/check_json.cmake" > /dev/null 2>&1 ;;
    *.png) [ "$(tail -c 8 "$f" | od -An -tx1 | tr -d ' \n')" = "49454e44ae426082" ] ;;
    *.csv) [ "$(tail -c 1 "$f" | od -An -tx1 | tr -d ' \n')" = "0a" ] && head -1 "$f" | grep -q '^t,' ;;
    params.yaml) "$cli" simulate --subject "$repo/data/P1.yaml" --params "$f" --experiment 2 --duration 0.05 \
                   --out "$work/check_params.csv" > /dev/null 2>&1 ;;
    *) return 1 ;;
  esac
}

failures=0 killed_early=0 temporaries=""
for i in $(seq 1 "$kills"); do
  # moment i of KILLS over 1.1 x the reference duration, jittered by +-40 % of a slot
  delay=$(awk -v d="$duration" -v i="$i" -v n="$kills" -v r="$RANDOM" \
            'BEGIN { printf "%.3f", d * 1.1 * (i - 0.5 + 0.8 * (r / 32767 - 0.5)) / n }')
  "$cli" --subject "$subject" --out "$out" $fast > "$work/run$i.log" 2>&1 &
  pid=$!
  sleep "$delay"
  kill -KILL "$pid" 2> /dev/null && killed_early=$((killed_early + 1))
  wait "$pid" 2> /dev/null
  sleep 0.1  # a gnuplot child may still finish its temporary
  new=0 same=0
  for f in "$out"/* "$out"/.[!.]*; do
    [ -e "$f" ] || continue
    name=$(basename "$f")
    if [[ "$name" =~ ^\..+\.tmp\.[0-9]+\.[0-9]+$ || "$name" =~ ^\..+\.[0-9]+\.(png|gp|log)\.tmp$ ]]; then
      temporaries="$temporaries $name"
      continue
    fi
    if [ -f "$ref/$name" ] && cmp -s "$f" "$ref/$name"; then
      same=$((same + 1))
    elif complete "$f"; then
      new=$((new + 1))
    else
      echo "kill $i at $(printf '%.2f' "$delay") s: $name is neither the previous file nor complete"
      failures=$((failures + 1))
    fi
  done
  echo "kill $i at $(printf '%.2f' "$delay") s: $same files as before, $new complete new ones"
done
echo "$killed_early of $kills runs were killed before they ended"
[ -n "$temporaries" ] && echo "temporaries left by the kills (clearly named):$(echo "$temporaries" | tr ' ' '\n' | sort -u | tr '\n' ' ')"

# A complete run after the kills: the results are whole again, and the atomic writes'
# temporaries of killed runs are gone.
"$cli" --subject "$subject" --out "$out" $fast > "$work/final.log" 2>&1 ||
  { echo "final run failed"; cat "$work/final.log"; exit 1; }
for f in "$ref"/*; do
  name=$(basename "$f")
  [ -f "$out/$name" ] || { echo "final run lacks $name"; failures=$((failures + 1)); }
done
left=$(ls -A "$out" | grep -E '^\..+\.tmp\.[0-9]+\.[0-9]+$' || true)
[ -z "$left" ] || { echo "atomic-write temporaries not cleaned by the next run: $left"; failures=$((failures + 1)); }
others=$(ls -A "$out" | grep -E '\.tmp' | grep -vE '^\..+\.tmp\.[0-9]+\.[0-9]+$' || true)
[ -z "$others" ] || echo "note: other temporaries still present after the final run: $(echo $others)"
[ "$killed_early" -ge $((kills / 2)) ] || { echo "too few runs were killed while running ($killed_early)"; failures=$((failures + 1)); }
[ "$failures" -eq 0 ] || { echo "FAILED: $failures problems"; exit 1; }
echo "killed $kills times: every file was the previous one, a complete new one, or absent"
