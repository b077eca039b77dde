#!/usr/bin/env bash
# One case of the bad-input catalogue (tests/data/catalogue/cases.txt): runs armfit_cli with
# the case's arguments and checks its exit status, that its output (stderr, then stdout)
# holds the case's message fragment exactly (parts separated by " ... " each), that no sanitizer or runtime report appears, and
# that a run that failed on its input left nothing in its output folder. The program runs in
# the case's own scratch folder (a relative results/ lands there), for at most 300 s. Args
# that begin with @SYNTH@ run armfit_synth (next to CLI) instead of armfit_cli. A line
# "@after NAME | absent:PATH present:PATH ..." adds checks on the files after the run (PATH
# relative to the scratch folder, or absolute; @OUT@ allowed): absent ones must not exist
# before or after it, present ones must exist after it,
# and the optional checks of the results folder (after " | folder: ").
# Results-folder cases (cases.txt, "Hardening II: results folder"): @OUT=NAME@ is @OUT@
# filled beforehand with results/NAME/ (an earlier result) and stale leftovers of a killed
# run beside it (a staging folder with a gnuplot temporary); @BESIDE=NAME@ puts results/NAME/
# beside it as OUT.interrupted; @HOLD_LOCK@ has another process hold the folder's lock while
# the case runs (its pid is @HOLDER@ in the message); @LOCK_IS_FOLDER@ puts a folder where
# the lock file goes. With @OUT=...@, a run that fails must leave the folder as it was and
# nothing new beside it (exit 4, refused: everything beside it as it was), and one that succeeds must leave nothing of the earlier result
# (no file of results/NAME/ byte for byte) and nothing beside it.
# Usage: run_catalogue_case.sh CLI CASES_FILE NAME SCRATCH_DIR REPO_DIR
set -u
cli=$1 cases=$2 name=$3 scratch=$4 repo=$5
cat_dir=$(cd "$(dirname "$cases")" && pwd)
line=$(grep -E "^${name} +\|" "$cases")
[ -n "$line" ] || { echo "no case '$name' in $cases"; exit 2; }
IFS='|' read -r _ status args message <<< "$line"
# The results-folder checks follow the message after " | folder: " (a message may hold '|').
results=""
if [[ $message == *" | folder: "* ]]; then results=${message#* | folder: } message=${message%% | folder: *}; fi
trim() { local s=$1; s=${s#"${s%%[![:space:]]*}"}; s=${s%"${s##*[![:space:]]}"}; printf '%s' "$s"; }
status=$(trim "$status") args=$(trim "$args") message=$(trim "$message") results=$(trim "$results")

work=$scratch/$name
rm -rf "$work"
mkdir -p "$work"
out=$work/out
plain_file=$work/a_regular_file
printf 'not a folder\n' > "$plain_file"
# Fast runs: no MAE surfaces, no diagnosis (when this armfit_cli has the flag).
fast="--no-surfaces"
"$cli" --help 2>/dev/null | grep -q -- '--no-diagnose' && fast="$fast --no-diagnose"
args=${args//@CAT@/$cat_dir}
args=${args//@REPO@/$repo}
args=${args//@OUT@/$out}
args=${args//@FILE@/$plain_file}
args=${args//@FAST@/$fast}
fixture=""
if [[ "$args" =~ @OUT=([A-Za-z0-9_]+)@ ]]; then
  fixture=$cat_dir/results/${BASH_REMATCH[1]}
  cp -a "$fixture" "$out"
  mkdir -p "$work/.out.staging.999999999"  # a killed run's: pid 999999999 runs nowhere
  printf 'cut' > "$work/.out.staging.999999999/.fit.png.999999999.png.tmp"
  args=${args//"@OUT=${BASH_REMATCH[1]}@"/$out}
fi
if [[ "$args" =~ @BESIDE=([A-Za-z0-9_]+)@ ]]; then
  cp -a "$cat_dir/results/${BASH_REMATCH[1]}" "$out.interrupted"
  args=${args//"@BESIDE=${BASH_REMATCH[1]}@"/}
fi
if [[ "$args" == *@LOCK_IS_FOLDER@* ]]; then
  mkdir -p "$work/.out.lock"
  args=${args//@LOCK_IS_FOLDER@/}
fi
holder=""
if [[ "$args" == *@HOLD_LOCK@* ]]; then
  # flock(1) holds the lock; its child writes its pid into the lock file, as armfit does.
  flock -x "$work/.out.lock" bash -c 'echo $$ > "$0"; exec sleep 60' "$work/.out.lock" &
  for _ in $(seq 1 100); do
    holder=$(cat "$work/.out.lock" 2> /dev/null)
    [ -n "$holder" ] && break
    sleep 0.05
  done
  [ -n "$holder" ] || { echo "case $name: the lock holder did not start"; exit 2; }
  trap 'kill "$holder" 2> /dev/null' EXIT
  args=${args//@HOLD_LOCK@/}
fi
message=${message//@HOLDER@/$holder}
# Inputs that cannot be kept in the repository: a FIFO with no writer, a 17 MiB file (sparse).
if [[ $args == *@FIFO@* ]]; then mkfifo "$work/fifo.yaml" && args=${args//@FIFO@/$work/fifo.yaml}; fi
if [[ $args == *@BIG@* ]]; then truncate -s 17M "$work/big.yaml" && args=${args//@BIG@/$work/big.yaml}; fi
read -r -a argv <<< "$args"
program=$cli
if [ "${argv[0]:-}" = "@SYNTH@" ]; then
  program=$(dirname "$cli")/armfit_synth
  argv=("${argv[@]:1}")
fi
after=$(grep -E "^@after ${name} +\|" "$cases" | cut -d'|' -f2-)
after=${after//@OUT@/$out}
read -r -a checks <<< "$after"
for c in "${checks[@]}"; do
  case $c in
    absent:*) p=${c#absent:}; [[ $p = /* ]] || p=$work/$p
              if [ -e "$p" ]; then echo "case $name: $p exists before the run; remove it"; exit 1; fi ;;
    present:*) ;;
    *) echo "case $name: unknown @after check '$c'"; exit 2 ;;
  esac
done
# What lies beside the results folder before the run (its staging, lock, .interrupted).
beside() { ls -A "$work" | grep -E '^\.?out\.' | tr '\n' ' '; }
if [ -n "$fixture" ]; then
  cp -a "$out" "$work/before"
  [ -d "$out.interrupted" ] && cp -a "$out.interrupted" "$work/before.interrupted"
  beside_before=$(beside)
fi

(cd "$work" && exec timeout 300 "$program" "${argv[@]}") > "$work/stdout" 2> "$work/stderr" < /dev/null
rc=$?
fail() {
  echo "case $name: $1"
  echo "command: $program ${argv[*]}"
  echo "--- stderr"; cat "$work/stderr"
  echo "--- stdout (last 20 lines)"; tail -20 "$work/stdout"
  exit 1
}
[ "$rc" = "$status" ] || fail "exit status $rc, expected $status"
if grep -qE 'AddressSanitizer|LeakSanitizer|runtime error:|terminate called|Segmentation fault' "$work/stderr"; then
  fail "sanitizer or runtime report"
fi
# The fragment, or its parts separated by " ... " (paths in between), each exactly.
rest=$message
while [ -n "$rest" ]; do
  part=${rest%% ... *}
  [ "$part" = "$rest" ] && rest="" || rest=${rest#* ... }
  grep -qF -- "$part" "$work/stderr" || grep -qF -- "$part" "$work/stdout" ||
    fail "output lacks the message: $part"
done
if [ -z "$fixture" ] && [ "$rc" -eq 1 ] && [ -d "$out" ] && [ -n "$(ls -A "$out")" ]; then
  fail "failed on its input but left files in $out: $(ls -A "$out" | tr '\n' ' ')"
fi
for c in "${checks[@]}"; do
  p=${c#*:}
  [[ $p = /* ]] || p=$work/$p
  case $c in
    absent:*) [ -e "$p" ] && fail "the run created $p" ;;
    present:*) [ -e "$p" ] || fail "the run did not create $p" ;;
  esac
done
# The results folder (optional, after " | folder: "; items separated by " ; "): NAME must exist,
# !NAME must not, "NAME: TEXT" must hold TEXT (white space ignored on both sides, so a JSON
# array may be written on one line).
rest=$results
while [ -n "$rest" ]; do
  item=${rest%% ; *}
  [ "$item" = "$rest" ] && rest="" || rest=${rest#* ; }
  case $item in
    !*) [ ! -e "$out/${item#!}" ] || fail "results folder holds ${item#!}" ;;
    *": "*)
      f=${item%%: *} text=${item#*: }
      [ -f "$out/$f" ] || fail "results folder lacks $f"
      tr -d ' \t\n' < "$out/$f" | grep -qF -- "$(printf '%s' "$text" | tr -d ' \t\n')" ||
        fail "$f lacks: $text" ;;
    *) [ -e "$out/$item" ] || fail "results folder lacks $item" ;;
  esac
done
if [ -n "$fixture" ] && [ "$rc" -ne 0 ]; then
  diff -r "$work/before" "$out" > /dev/null || fail "the earlier result changed: $(diff -rq "$work/before" "$out" | head -3)"
  if [ -d "$work/before.interrupted" ]; then
    diff -r "$work/before.interrupted" "$out.interrupted" > /dev/null || fail "$out.interrupted changed"
  fi
  # Refused (exit 4): nothing touched at all. Failed later: a killed run's staging may have
  # been removed, but nothing new is left.
  if [ "$rc" -eq 4 ]; then
    [ "$(beside)" = "$beside_before" ] || fail "beside the results folder: [$(beside)], before the run: [$beside_before]"
  else
    for n in $(beside); do
      [[ " $beside_before " == *" $n "* ]] || fail "left beside the results folder: $n"
    done
  fi
elif [ -n "$fixture" ]; then
  for f in "$fixture"/*; do
    n=$(basename "$f")
    if [ -e "$out/$n" ] && cmp -s "$f" "$out/$n"; then fail "the earlier run's $n is mixed into the new result"; fi
  done
  hidden=$(ls -A "$out" | grep '^\.' | tr '\n' ' ')
  [ -z "$hidden" ] || fail "hidden files in the new result: $hidden"
  [ -z "$(beside)" ] || fail "left beside the new result: $(beside)"
fi
echo "case $name: exit $rc, message found: $message${after:+; after the run: $after}${results:+; results: $results}"
