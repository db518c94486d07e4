#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, CMake preset "fuzz": clang, ASan + UBSan, in build-fuzz)
# and runs each for SECONDS (default 60), at most two at a time, from seeds taken from the
# repository. Exits 1 on any crash, sanitizer report, leak, timeout (one input over 10 s) or
# out-of-memory (over 2 GB), naming the reproducer; rerun one with
#   build-fuzz/fuzz/fuzz_TARGET REPRODUCER
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]     TARGET: scenario bvh estimates run_folder detections (all)
#
# Installs clang and libFuzzer first (scripts/install-deps.sh fuzz), so it runs on a fresh
# Debian 12. Work folder build-fuzz/work (git-ignored): seeds/ (copied from the repository on
# every run), corpus/ (what the fuzzers found; kept between runs), artifacts/ (reproducers),
# logs/. The targets' scratch files go to /dev/shm (removed at the end).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
[ $# -gt 0 ] && shift
all=(scenario bvh estimates run_folder detections)
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=("${all[@]}")
for t in "${targets[@]}"; do
  [[ " ${all[*]} " == *" $t "* ]] || { echo "fuzz: unknown target '$t' (expected: ${all[*]})" >&2; exit 2; }
done
[[ "$seconds" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz: SECONDS must be a positive whole number, got '$seconds'" >&2; exit 2; }

bash scripts/install-deps.sh fuzz
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz -j2
bin=build-fuzz/fuzz
work=build-fuzz/work
rm -rf "$work/seeds" "$work/logs" "$work/tmp"
mkdir -p "$work/logs" "$work/tmp"
for t in "${all[@]}"; do mkdir -p "$work/seeds/$t" "$work/corpus/$t" "$work/artifacts/$t"; done

# Seeds: the repository's own files, copied (never committed twice).
cp scenarios/*.yaml "$work/seeds/scenario/"
find tests -name '*.yaml' -not -path '*/node_modules/*' | while read -r f; do
  cp "$f" "$work/seeds/scenario/$(echo "$f" | tr / _)"
done
# BVH: the committed clips cut to their first 40 frames (the retargeting of a whole clip would
# make each run slow), and the tests' rigs of every naming scheme (fuzz/write_seeds.cpp).
for f in assets/mocap/*.bvh; do
  awk 'BEGIN { n = -1 }
       /^Frames:/ { n = ($2 < 40 ? $2 : 40); print "Frames: " n; next }
       n < 0 || /^Frame Time:/ { print; next }
       n > 0 { print; n-- }' "$f" | tr -d '\r' > "$work/seeds/bvh/$(basename "$f")"
done
"$bin/fuzz_write_seeds" "$work/seeds/bvh" "$work/seeds/estimates" "$work/seeds/detections"
# Estimates: the examples in the protocol's documentation, one file per example block.
awk '/^```json$/ { n++; out = sprintf("'"$work"'/seeds/estimates/protocol_%02d.jsonl", n); next }
     /^```/ { out = ""; next }
     out != "" { print > out }' bench/PROTOCOL.md
cat "$work"/seeds/estimates/protocol_*.jsonl | grep -E '"schema":"posebench.estimates/1"|^\{"frame":[0-9]+,"valid"' \
  > "$work/seeds/estimates/protocol_all.jsonl" || true
# Run folders: the committed baseline and the tests' run folders, each packed into one input
# ("=== NAME" before each file; fuzz/run_folder_fuzz.cpp unpacks it).
for d in reports/baseline/ci tests/bench/data/check_run tests/bench/data/report_run; do
  (cd "$d" && for f in run.json timing.json results/*/*.json; do
     if [ -f "$f" ]; then echo "=== $f"; cat "$f"; fi
   done) > "$work/seeds/run_folder/$(echo "$d" | tr / _)"
done

# The targets' scratch folders, in memory where possible: rewriting a file per input on ext4 is
# 5-10 times slower than the parsing.
scratch=$(mktemp -d /dev/shm/posebench-fuzz.XXXXXX 2>/dev/null || mktemp -d "$PWD/$work/tmp/run.XXXXXX")
declare -A target_of=()  # pid -> target, of the fuzzers running
# On the way out (an error, Ctrl-C) the fuzzers this script started stop before their folder goes.
trap 'for p in "${!target_of[@]}"; do kill "$p" 2>/dev/null; done; wait; rm -rf "$scratch"' EXIT
export TMPDIR="$scratch"
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
symbolizer=/usr/lib/llvm-14/bin/llvm-symbolizer
[ -x "$symbolizer" ] && export ASAN_SYMBOLIZER_PATH="$symbolizer"

run_one() {  # in the background: the fuzzer takes the subshell's pid
  local t=$1 dict=()
  [ -f "fuzz/$t.dict" ] && dict=(-dict="fuzz/$t.dict")
  exec "$bin/fuzz_$t" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
    "${dict[@]}" -artifact_prefix="$work/artifacts/$t/" "$work/corpus/$t" "$work/seeds/$t" \
    > "$work/logs/$t.log" 2>&1
}

echo "fuzz: ${targets[*]} for ${seconds} s each, 2 at a time (logs in $work/logs)"
failed=()
report() {  # target, exit status
  local t=$1 rc=$2 log="$work/logs/$1.log"
  if [ "$rc" -eq 0 ] && ! grep -qE '^==[0-9]+==ERROR|runtime error:|Test unit written to' "$log"; then
    echo "fuzz: $t: $(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -1)"
  else
    failed+=("$t")
    echo "fuzz: $t FAILED (exit $rc), log $log:" >&2
    grep -E 'ERROR: |runtime error:|SUMMARY:|^#[0-9]+[[:space:]]+DONE' "$log" | head -20 >&2 || tail -30 "$log" >&2
    grep -oE 'Test unit written to .*' "$log" | sed "s|Test unit written to |fuzz: $t: reproducer: |" >&2 || true
  fi
}
wait_one() {
  local pid rc
  set +e; wait -n -p pid; rc=$?; set -e
  report "${target_of[$pid]}" "$rc"
  unset "target_of[$pid]"
}
for t in "${targets[@]}"; do
  [ ${#target_of[@]} -ge 2 ] && wait_one
  run_one "$t" &
  target_of[$!]=$t
done
while [ ${#target_of[@]} -gt 0 ]; do wait_one; done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: FAILED: ${failed[*]}" >&2
  exit 1
fi
echo "fuzz: passed: ${targets[*]}"
