#!/usr/bin/env bash
# The renderer's 2-core throughput as issue 2 states it: one benchmark process per core, both at
# once, frames/s summed over the two, median over REPS rounds (default 5).
#
#   scripts/render-speed.sh [REPS] [FILTER]
#
# FILTER is a Google Benchmark regex (default: the three figures of issue 2). Needs a build in
# build/ (scripts/test.sh or cmake --build build --target posebench_micro), or POSEBENCH_MICRO
# set to another posebench_micro (to compare two builds in one sitting: the machine's speed
# drifts by 20 % over an hour, so only figures taken together compare).
set -euo pipefail
cd "$(dirname "$0")/.."
reps=${1:-5}
filter=${2:-'BM_Render(Pinhole320x240|Pinhole640x480|Fisheye640x480)/'}
bin=${POSEBENCH_MICRO:-build/bench/posebench_micro}
if [ ! -x "$bin" ]; then
  echo "render-speed: $bin not found; build first (cmake --build build --target posebench_micro)" >&2
  exit 2
fi
cores=$(nproc)
if [ "$cores" -lt 2 ]; then
  echo "render-speed: needs 2 cores, this machine has $cores" >&2
  exit 2
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for r in $(seq "$reps"); do
  taskset -c 0 "$bin" --benchmark_filter="$filter" --benchmark_min_time=1 > "$tmp/core0" 2>&1 &
  taskset -c 1 "$bin" --benchmark_filter="$filter" --benchmark_min_time=1 > "$tmp/core1" 2>&1
  wait
  # name -> items/s per core, summed.
  awk '/^BM_/ { for (i = 1; i <= NF; ++i) if ($i ~ /^items_per_second=/) {
         split($i, kv, "="); v = kv[2]; sub(/\/s$/, "", v); k = (v ~ /k$/); sub(/k$/, "", v);
         s[$1] += k ? 1000 * v : v } }
       END { for (n in s) printf "%s %.1f\n", n, s[n] }' "$tmp/core0" "$tmp/core1" >> "$tmp/sums"
  for out in "$tmp/core0" "$tmp/core1"; do
    if ! grep -q '^BM_.*items_per_second=' "$out"; then
      echo "render-speed: no benchmark matched '$filter' or it failed; its output:" >&2
      cat "$out" >&2
      exit 1
    fi
  done
  if [ -t 2 ]; then printf 'render-speed: round %d/%d\r' "$r" "$reps" >&2; fi
done
if [ -t 2 ]; then echo >&2; fi
label=$(grep -m1 -o 'egl;[^|]*\|osmesa;[^|]*' "$tmp/core0" | sed 's/ *$//' || true)
echo "2 processes on cores 0 and 1, $reps rounds; ${label:-renderer unknown}"
printf '%-40s %12s   %s\n' benchmark "median fps" "rounds"
for name in $(awk '{print $1}' "$tmp/sums" | sort -u); do
  values=$(awk -v n="$name" '$1 == n {print $2}' "$tmp/sums" | sort -n)
  median=$(echo "$values" | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}')
  printf '%-40s %12.1f   %s\n' "$name" "$median" "$(echo $values)"
done
