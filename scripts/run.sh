#!/usr/bin/env bash
# The main job: builds posebench and renders the default suite into out/ (sequences, movies,
# contact sheets). Installs what it needs first, so it works on a fresh Debian 12 machine.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
build_dir=${POSEBENCH_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j"$(nproc)" --target posebench
"$build_dir/bench/posebench" render scenarios/default.yaml --out "${1:-out/default}" --overwrite
