#!/usr/bin/env bash
# Killing or interrupting armfit_cli --subject at any moment never loses or damages a
# complete result, and never mixes two runs' files (docs/hardening-results-folder.md). A
# reference result with files a fast run does not write (MAE surfaces, diagnosis) fills the
# results folder; then KILLS fast runs (--no-surfaces --no-diagnose) into the same folder
# each get SIGNAL, sent to their whole process group (gnuplot included, as a Ctrl-C
# in a terminal does), at moments spread over a run (with jitter), the last ones while
# gnuplot draws a figure (30 % of them). After each, the folder state must be one of:
#  - the run ended before the signal (exit 0): the folder holds exactly the fast run's files,
#    each complete, result.json not interrupted: nothing of the reference mixed in;
#  - it was interrupted (exit 128 + signal): the folder is byte-identical to the reference,
#    and for SIGINT, SIGTERM and SIGHUP the interrupted result is beside it in OUT.interrupted,
#    exactly the fast run's files, each complete (JSON parses, PNG ends in IEND, CSV has
#    its header and final newline, params.yaml reads back), marked interrupted, with
#    nothing of an earlier OUT.interrupted in it, and no staging folder or lock file left.
# SIGKILL may leave a staging folder; a final complete run must remove it.
# Usage: kill_test.sh CLI SUBJECT WORK_DIR [KILLS] [SIGNAL: KILL|INT|TERM|HUP]
set -u
cli=$1 subject=$2 work=$3 kills=${4:-20} sig=${5:-KILL}
cmake=${CMAKE_COMMAND:-cmake}
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/.." && pwd)
signum=$(kill -l "$sig") || { echo "unknown signal $sig"; exit 2; }
rm -rf "$work"
mkdir -p "$work"
out=$work/out ref=$work/reference fast_ref=$work/fast
fast="--no-surfaces"
"$cli" --help 2>/dev/null | grep -q -- '--no-diagnose' && fast="$fast --no-diagnose"
set -m  # each run in a process group of its own, so that the signal can go to the whole group

now() { date +%s.%N; }
t0=$(now)
"$cli" --subject "$subject" --out "$fast_ref" $fast > "$work/fast.log" 2>&1 ||
  { echo "fast run failed"; cat "$work/fast.log"; exit 1; }
duration=$(awk -v a="$(now)" -v b="$t0" 'BEGIN { print a - b }')
fast_names=$(ls -A "$fast_ref" | sort | tr '\n' ' ')
# The reference: that result plus files of a full run that a fast one does not write
# (their contents do not matter, only that they must not survive into a new result).
cp -a "$fast_ref" "$ref"
cp "$fast_ref/fit.png" "$ref/mae_surfaces.png"
printf '# Diagnosis (a full run of the reference)\n' > "$ref/diagnosis.md"
echo "fast run: $(printf '%.2f' "$duration") s, $(ls -A "$fast_ref" | wc -l) files; reference: $(ls -A "$ref" | wc -l) files"
cp -a "$ref" "$out"

complete() {  # FILE: complete by its kind?
  local f=$1 name
  name=$(basename "$f")
  case "$name" in
    *.json) "$cmake" -DFILE="$f" -P "$here/check_json.cmake" > /dev/null 2>&1 ;;
    *.png) [ "$(tail -c 8 "$f" | od -An -tx1 | tr -d ' \n')" = "49454e44ae426082" ] ;;
    *.csv) [ "$(tail -c 1 "$f" | od -An -tx1 | tr -d ' \n')" = "0a" ] && head -1 "$f" | grep -q '^t,' ;;
    *.sto) [ "$(tail -c 1 "$f" | od -An -tx1 | tr -d ' \n')" = "0a" ] && grep -q '^endheader$' "$f" &&
           [ "$(sed -n 's/^nRows=//p' "$f")" -eq "$(( $(wc -l < "$f") - $(grep -n '^endheader$' "$f" | cut -d: -f1) - 1 ))" ] ;;
    params.yaml) "$cli" simulate --subject "$repo/data/P1.yaml" --params "$f" --experiment 2 --duration 0.05 \
                   --out "$work/check_params.csv" > /dev/null 2>&1 ;;
    *) return 1 ;;
  esac
}

# gnuplot_children PID: the pids of PID's gnuplot children, from /proc/*/stat (pid, (comm),
# state, ppid): no procps needed, which a minimal Debian lacks. Through cat, which goes on
# past a process that ended since the glob (mawk would stop there).
gnuplot_children() {
  cat /proc/[0-9]*/stat 2> /dev/null | awk -v parent="$1" '$2 == "(gnuplot)" && $4 == parent { print $1 }'
}

failures=0
problem() { echo "  $sig $i at $moment: $1"; failures=$((failures + 1)); }

# DIR STATE: DIR holds exactly the fast run's files, each complete, top-level "interrupted"
# of result.json = STATE (true/false).
check_fast_result() {
  local dir=$1 state=$2 names f
  names=$(ls -A "$dir" | sort | tr '\n' ' ')
  [ "$names" = "$fast_names" ] || problem "$(basename "$dir") holds [$names], expected the fast run's [$fast_names]"
  for f in "$dir"/*; do
    [ -e "$f" ] || continue
    complete "$f" || problem "$(basename "$dir")/$(basename "$f") is not complete"
  done
  grep -qE "^  \"interrupted\": $state,?\$" "$dir/result.json" 2> /dev/null ||
    problem "$(basename "$dir")/result.json is not marked \"interrupted\": $state"
}

nfig=$((kills * 3 / 10))  # the last 30 % of the moments: while gnuplot draws
interrupted=0 finished=0 during_figures=0
for i in $(seq 1 "$kills"); do
  figure_moment=$((i > kills - nfig))
  # an earlier interrupted result beside the folder must be replaced as a whole
  [ -d "$out.interrupted" ] && printf 't,x\n0,1\n' > "$out.interrupted/fit_exp9_9kg.csv"
  "$cli" --subject "$subject" --out "$out" $fast > "$work/run$i.log" 2>&1 &
  pid=$!
  g=""
  if [ "$figure_moment" = 1 ]; then
    # while gnuplot draws figure k (k = 1, 2, 3: recordings figures, then fit.png); polled
    # as fast as /proc can be read (bash's clock, no process per check but the scan)
    want=$(( (i % 3) + 1 )) seen=0 last="" moment="figure $want"
    deadline=$(( ${EPOCHREALTIME/./} + 3000000 * ${duration%.*} + 8000000 ))
    while kill -0 "$pid" 2> /dev/null && [ "${EPOCHREALTIME/./}" -lt "$deadline" ]; do
      g=$(gnuplot_children "$pid" | head -1)
      if [ -n "$g" ] && [ "$g" != "$last" ]; then
        last=$g seen=$((seen + 1))
        [ "$seen" -ge "$want" ] && break
      fi
      g=""
    done
  else
    # moment i of the first KILLS - NFIG over 1.1 x the run's duration, jittered by +-40 % of a slot
    moment=$(awk -v d="$duration" -v i="$i" -v n="$((kills - nfig))" -v r="$RANDOM" \
               'BEGIN { printf "%.3f", d * 1.1 * (i - 0.5 + 0.8 * (r / 32767 - 0.5)) / n }')
    sleep "$moment"
    moment="$moment s"
  fi
  kill -s "$sig" -- "-$pid" 2> /dev/null
  # gnuplot (in a group of its own) still there after the signal: it came while it drew
  gnuplot_running=0
  [ -n "$g" ] && kill -0 "$g" 2> /dev/null && gnuplot_running=1
  wait "$pid" 2> /dev/null
  rc=$?
  sleep 0.1  # a gnuplot child may still finish its temporary
  if [ "$rc" = 0 ]; then
    finished=$((finished + 1))
    check_fast_result "$out" false
    [ -e "$out.interrupted" ] && problem "the superseded $out.interrupted was not removed"
    rm -rf "$out" && cp -a "$ref" "$out"
    state="ended before the signal: a complete new result"
  elif [ "$rc" = $((128 + signum)) ]; then
    interrupted=$((interrupted + 1))
    [ "$figure_moment" = 1 ] && [ "$gnuplot_running" -gt 0 ] && during_figures=$((during_figures + 1))
    diff -r "$ref" "$out" > /dev/null || problem "the earlier complete result changed: $(diff -rq "$ref" "$out" | head -3)"
    if [ "$sig" != KILL ]; then
      if [ -d "$out.interrupted" ]; then check_fast_result "$out.interrupted" true
      else problem "no $out.interrupted"; fi
      left=$(ls -A "$work" | grep -E '^\.out\.' | tr '\n' ' ')
      [ -z "$left" ] || problem "left beside the folder: $left"
      grep -q "the earlier complete result in $out/ is kept" "$work/run$i.log" ||
        problem "no message that the earlier result is kept"
    fi
    state="interrupted: earlier result intact$([ "$sig" != KILL ] && echo ", interrupted one beside it")"
  else
    problem "exit status $rc, expected $((128 + signum)) (or 0 when the run had ended): $(grep -v warning "$work/run$i.log" | tail -2)"
    state="?"
  fi
  echo "$sig $i at $moment$([ "$gnuplot_running" -gt 0 ] && echo ' (gnuplot running)'): exit $rc, $state"
done
echo "$interrupted of $kills runs were interrupted ($during_figures while gnuplot drew), $finished had ended"

# A complete run after the kills: the folder holds the new result only, and nothing of the
# killed runs is left beside it.
"$cli" --subject "$subject" --out "$out" $fast > "$work/final.log" 2>&1 ||
  { echo "final run failed"; cat "$work/final.log"; exit 1; }
i=final moment=end
check_fast_result "$out" false
left=$(ls -A "$work" | grep -E '^\.out\.|^out\.interrupted$' | tr '\n' ' ')
[ -z "$left" ] || problem "left beside the folder after a complete run: $left"
[ "$interrupted" -ge $((kills / 2)) ] || problem "too few runs were interrupted ($interrupted)"
[ "$during_figures" -ge $(( (nfig + 1) / 2 )) ] || problem "too few signals while gnuplot drew ($during_figures)"
[ "$failures" -eq 0 ] || { echo "FAILED: $failures problems"; exit 1; }
echo "$sig to the process group $kills times: every time the earlier result intact or a complete new one, nothing mixed"
