#!/usr/bin/env bash
# The main job: builds posebench, renders the default suite (sequences, movies, contact
# sheets), runs every estimator on it and writes a report. Installs what it needs first, so it
# works on a fresh Debian 12 machine. Output goes to out/ (or the folder given):
#   out/default/<scenario>/   rendered sequences        out/run/      results (run folder)
#   out/report/index.html     the report (summary.md beside it)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
build_dir=${POSEBENCH_BUILD_DIR:-build}
out=${1:-out}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j"$(nproc)" --target posebench
"$build_dir/bench/posebench" render scenarios/default.yaml --out "$out/default" --overwrite
"$build_dir/bench/posebench" run scenarios/default.yaml --out "$out/run" --overwrite
"$build_dir/bench/posebench" report "$out/run" --out "$out/report" --overwrite
echo "report: $out/report/index.html"
