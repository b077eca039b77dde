#!/usr/bin/env bash
# Runs each libFuzzer target of the "fuzz" preset for SECONDS (default 60; fuzz_gnuplot, one
# small function whose coverage saturates in seconds, for a third of it) from its seed
# corpus (tests/fuzz/corpus/<target>, the good and bad files of tests/data, the regression
# inputs), under ASan + UBSan. A crash, sanitizer report, leak, timeout (> 10 s for one
# input) or out-of-memory (> 2 GB) fails the run; the input is kept in
# BUILD_DIR/fuzz-findings/ and belongs, once fixed, in tests/fuzz/regressions/<target>/.
# Usage: run_fuzzers.sh BUILD_DIR [SECONDS]
set -u
build=$1 seconds=${2:-60}
here=$(cd "$(dirname "$0")" && pwd)
data=$(cd "$here/../data" && pwd)
findings=$build/fuzz-findings
mkdir -p "$findings"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:print_stacktrace=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
status=0
for t in ${FUZZ_TARGETS:-subject params vicon gnuplot c3d}; do
  time_limit=$seconds
  case $t in
    subject) seeds=("$here/corpus/subject" "$data/good" "$data/bad"); dict=$here/yaml.dict ;;
    params) seeds=("$here/corpus/params" "$data/bad"); dict=$here/yaml.dict ;;
    vicon) seeds=("$here/corpus/vicon" "$data/vicon/good" "$data/vicon/bad" "$data/vicon/angle/bad"); dict=$here/csv.dict ;;
    gnuplot) seeds=("$here/corpus/gnuplot" "$data/bad"); dict=$here/gnuplot.dict
             time_limit=$(( (seconds + 2) / 3 )) ;;
    c3d) seeds=("$here/corpus/c3d"); dict=$here/c3d.dict ;;
  esac
  work=$build/fuzz-corpus/$t  # new inputs found this run (scratch)
  rm -rf "$work"
  mkdir -p "$work"
  start=$(date +%s)
  "$build/tests/fuzz/fuzz_$t" -max_total_time="$time_limit" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -dict="$dict" -artifact_prefix="$findings/$t-" \
    "$work" "${seeds[@]}" "$here/regressions/$t" > "$build/fuzz-$t.log" 2>&1
  rc=$?
  runs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$build/fuzz-$t.log" | grep -oE '[0-9]+$')
  cov=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$build/fuzz-$t.log" | grep -oE 'cov: [0-9]+ ft: [0-9]+')
  echo "fuzz_$t: $(( $(date +%s) - start )) s, ${runs:-?} inputs executed, ${cov:-}, $(ls "$work" | wc -l) new corpus inputs, exit $rc"
  if [ "$rc" -ne 0 ]; then
    status=1
    echo "fuzz_$t FOUND A PROBLEM (log: $build/fuzz-$t.log):"
    grep -E 'ERROR|SUMMARY|runtime error|terminate called|what\(\)|Test unit written' "$build/fuzz-$t.log" | head -20
    # The stack (frames in armfit's code) and the input itself, so that a finding on a
    # machine whose build folder is gone can still be reproduced from this output.
    grep -E '^ *#[0-9]+ .* in (armfit|LLVMFuzzerTestOneInput)' "$build/fuzz-$t.log" | head -15
    for f in "$findings/$t-"*; do
      [ -f "$f" ] || continue
      if [ "$(stat -c %s "$f")" -le 4096 ]; then
        echo "input $(basename "$f"), base64:"
        base64 -w 100 "$f"
      fi
    done
  fi
done
exit $status
