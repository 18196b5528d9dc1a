#!/usr/bin/env bash
# Runs the micro-benchmarks and records them: benchmarks/results/micro.json (Google Benchmark's JSON)
# and benchmarks/results/micro.md (a short table), plus the factor subset with the analytic-vs-autodiff
# speed-ups in benchmarks/results/factors.json and factors.md, and the simulator's rendering throughput in
# benchmarks/results/render.json and render.md (with the machine's load average, as the machine is shared).
# Usage: run_benchmarks.sh [BUILD_DIR] [render]  (`render`: only the rendering benchmark)
set -euo pipefail
BUILD_DIR=${1:-build}
cd "$(dirname "$0")/.."
mkdir -p benchmarks/results

render_benchmark() {
  load_average() { uptime | sed 's/.*load average: //'; }
  local load_before
  load_before=$(load_average)
  "$BUILD_DIR/bin/mvp_bench" --benchmark_filter=Render --benchmark_out=benchmarks/results/render.json \
    --benchmark_out_format=json
  python3 scripts/render_benchmark_table.py benchmarks/results/render.json "$load_before" "$(load_average)" \
    > benchmarks/results/render.md
  cat benchmarks/results/render.md
}
if [[ "${2:-}" == render ]]; then
  render_benchmark
  exit 0
fi

"$BUILD_DIR/bin/mvp_bench" --benchmark_filter=-Render --benchmark_out=benchmarks/results/micro.json \
  --benchmark_out_format=json --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
python3 scripts/benchmark_table.py benchmarks/results/micro.json > benchmarks/results/micro.md
python3 scripts/factor_benchmarks.py benchmarks/results/micro.json benchmarks/results/factors.json \
  benchmarks/results/factors.md
cat benchmarks/results/micro.md
cat benchmarks/results/factors.md

render_benchmark

# Bag conversion memory on a 1 GiB synthetic bag (written to the build folder and removed afterwards).
"$BUILD_DIR/bin/bag_convert_memory" "$BUILD_DIR" 1024 benchmarks/results/bag_convert_memory.json
python3 - <<'PY' > benchmarks/results/bag_convert_memory.md
import json
r = json.load(open("benchmarks/results/bag_convert_memory.json"))
print("| bag size | convert time | convert peak RSS |")
print("|---:|---:|---:|")
print(f"| {r['bag_size_mib']:.0f} MiB | {r['convert_seconds']:.1f} s | {r['convert_peak_rss_mib']:.1f} MiB |")
PY
cat benchmarks/results/bag_convert_memory.md
