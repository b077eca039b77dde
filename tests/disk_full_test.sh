#!/usr/bin/env bash
# A full disk never replaces a complete result by a damaged one
# (docs/hardening-results-folder.md). On a small tmpfs holding an earlier complete result,
# runs of armfit_cli --subject get less free space than their results need, at several
# sizes so that the disk fills up in different files (CSVs, the figures: gnuplot exits 0
# after writing a truncated PNG). Each must exit 5 with a message that the disk is full,
# leave the earlier result byte-identical and nothing beside it; a run with room enough
# then replaces it. Needs to mount a tmpfs (root, CI); elsewhere it is skipped (exit 77,
# ctest SKIP_RETURN_CODE) with the reason.
# Usage: disk_full_test.sh CLI SUBJECT WORK_DIR
set -u
cli=$1 subject=$2 work=$3
rm -rf "$work"
mkdir -p "$work/mnt"
mnt=$work/mnt
fast="--no-surfaces"
"$cli" --help 2>/dev/null | grep -q -- '--no-diagnose' && fast="$fast --no-diagnose"
if ! err=$(mount -t tmpfs -o size=64k tmpfs "$mnt" 2>&1); then
  echo "SKIP: cannot mount a tmpfs here (${err:-mount failed}); the disk-full test needs root or CAP_SYS_ADMIN"
  exit 77
fi
trap 'umount "$mnt" 2> /dev/null' EXIT

"$cli" --subject "$subject" --out "$work/earlier" $fast > "$work/earlier.log" 2>&1 ||
  { echo "the earlier run failed"; cat "$work/earlier.log"; exit 1; }
earlier_kb=$(du -sk "$work/earlier" | cut -f1)
echo "earlier result: $earlier_kb kB on a tmpfs"

failures=0 png_failures=0
resize() { mount -o remount,size="$1"k "$mnt" || { echo "cannot resize the tmpfs"; exit 1; }; }
# free space in kB after the earlier result: from too little for the first CSV to just too
# little for the last figure (the fast run writes about as much as the earlier one)
for free in 16 60 120 180 240 265 290; do
  rm -rf "${mnt:?}"/* "$mnt"/.[!.]*
  resize $((earlier_kb * 3))
  cp -a "$work/earlier" "$mnt/out"
  resize $((earlier_kb + free))
  "$cli" --subject "$subject" --out "$mnt/out" $fast > "$work/run$free.log" 2> "$work/run$free.err"
  rc=$?
  message=$(grep -v '^warning' "$work/run$free.err" | head -1)
  echo "free $free kB: exit $rc: ${message:0:220}"
  if [ "$rc" -eq 0 ]; then
    cut=""
    for f in "$mnt"/out/*.png; do
      [ "$(tail -c 8 "$f" | od -An -tx1 | tr -d ' \n')" = "49454e44ae426082" ] || cut="$cut $(basename "$f")"
    done
    if [ -n "$cut" ]; then echo "  exit 0, but the results folder holds cut-short figures:$cut"
    else echo "  the run succeeded with $free kB free: the sizes no longer fill the disk"; fi
    failures=$((failures + 1))
    continue
  fi
  [ "$rc" -eq 5 ] || { echo "  exit status $rc, expected 5"; failures=$((failures + 1)); }
  echo "$message" | grep -q "results not written: .*(the disk is full: .*); $mnt/out is left as it was" ||
    { echo "  the message does not say that the disk is full and the earlier result is kept"; failures=$((failures + 1)); }
  echo "$message" | grep -q '\.png' && png_failures=$((png_failures + 1))
  diff -r "$work/earlier" "$mnt/out" > /dev/null ||
    { echo "  the earlier result changed: $(diff -rq "$work/earlier" "$mnt/out" | head -3)"; failures=$((failures + 1)); }
  left=$(ls -A "$mnt" | grep -v '^out$' | tr '\n' ' ')
  [ -z "$left" ] || { echo "  left beside the results folder: $left"; failures=$((failures + 1)); }
done
[ "$png_failures" -ge 1 ] || { echo "no size filled the disk while a figure was written"; failures=$((failures + 1)); }

# With room enough, the run replaces the earlier result.
rm -rf "${mnt:?}"/* "$mnt"/.[!.]*
resize $((earlier_kb * 3))
cp -a "$work/earlier" "$mnt/out"
"$cli" --subject "$subject" --out "$mnt/out" $fast > "$work/roomy.log" 2>&1 ||
  { echo "with $((earlier_kb * 2)) kB free the run failed:"; tail -3 "$work/roomy.log"; failures=$((failures + 1)); }
[ "$(ls "$mnt/out" | sort)" = "$(ls "$work/earlier" | sort)" ] || { echo "the roomy run wrote other files"; failures=$((failures + 1)); }
[ "$failures" -eq 0 ] || { echo "FAILED: $failures problems"; exit 1; }
echo "a full disk at 7 sizes: exit 5 each time, the earlier result intact, nothing left beside it ($png_failures while a figure was written)"
