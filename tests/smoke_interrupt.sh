#!/usr/bin/env bash
# Ctrl-C during a fit: armfit_cli stops cleanly, exits 130 and writes what it reached, marked
# as interrupted, with no temporary file left behind; with no earlier result, into OUT
# itself. Arguments: CLI SUBJECT OUT
set -u
cli=$1 subject=$2 out=$3
rm -rf "$out"
fast="--no-surfaces"
"$cli" --help 2>/dev/null | grep -q -- '--no-diagnose' && fast="$fast --no-diagnose"
"$cli" --subject "$subject" --out "$out" $fast > "$out.log" 2>&1 &
pid=$!
# Wait until the fit is under way (the recordings report is written before it starts, into
# the staging folder beside the results folder).
staging="$(dirname "$out")/.$(basename "$out").staging.$pid"
for _ in $(seq 1 100); do
  [ -f "$staging/recordings.json" ] && break
  sleep 0.1
done
sleep 0.5
kill -INT "$pid"
wait "$pid"
rc=$?
if [ "$rc" -ne 130 ]; then echo "exit status $rc, expected 130"; cat "$out.log"; exit 1; fi
grep -q '"interrupted": true' "$out/result.json" || { echo "result.json not marked interrupted"; exit 1; }
grep -q 'INTERRUPTED' "$out/params.yaml" || { echo "params.yaml not marked interrupted"; exit 1; }
# ... and both complete: result.json parses, params.yaml reads back as a parameters file.
"${CMAKE_COMMAND:-cmake}" -DFILE="$out/result.json" -P "$(dirname "$0")/check_json.cmake" ||
  { echo "result.json is not complete JSON"; exit 1; }
"$cli" simulate --subject "$subject" --params "$out/params.yaml" --experiment 2 --duration 0.05 \
  --out "$out.check.csv" > /dev/null || { echo "params.yaml does not read back"; exit 1; }
if ls -a "$out" | grep -q '\.tmp'; then echo "temporary files left: $(ls -a "$out")"; exit 1; fi
# No earlier result to keep: the interrupted one is the results folder itself, and neither
# the staging folder nor the lock file is left beside it.
[ ! -e "$out.interrupted" ] || { echo "$out.interrupted written though there was no earlier result"; exit 1; }
left=$(ls -A "$(dirname "$out")" | grep -F ".$(basename "$out")." || true)
[ -z "$left" ] || { echo "left beside $out: $left"; exit 1; }
echo "interrupted cleanly: $(grep -c . "$out/result.json") lines of result.json"
