#!/usr/bin/env bash
# Runs the micro-benchmarks and records them: benchmarks/results/micro.json (Google Benchmark's JSON)
# and benchmarks/results/micro.md (a short table).
set -euo pipefail
BUILD_DIR=${1:-build}
cd "$(dirname "$0")/.."
mkdir -p benchmarks/results
"$BUILD_DIR/bin/mvp_bench" --benchmark_out=benchmarks/results/micro.json --benchmark_out_format=json \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
python3 scripts/benchmark_table.py benchmarks/results/micro.json > benchmarks/results/micro.md
cat benchmarks/results/micro.md
