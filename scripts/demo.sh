#!/usr/bin/env bash
# `make demo`: simulate a short sequence on the built-in synthetic site, run the full pipeline, evaluate
# and plot. Everything is written under build/demo/. Needs only the repository.
set -euo pipefail
BUILD_DIR=${1:-build}
cd "$(dirname "$0")/.."
BIN="$BUILD_DIR/bin/mvp_slam"
OUT="$BUILD_DIR/demo"
mkdir -p "$OUT"

if ! "$BIN" simulate --help >/dev/null 2>&1 || "$BIN" simulate --help 2>&1 | grep -q "not available yet"; then
  echo "demo: the simulator has not landed yet, so there is no built-in sequence to run." >&2
  echo "demo: run a pipeline on your own dataset instead:" >&2
  echo "  $BIN run --config configs/dead_reckoning.yaml --dataset DIR --out RUN" >&2
  exit 2
fi

"$BIN" simulate --scenario configs/scenarios/demo.yaml --out "$OUT/dataset"
CONFIG=configs/full.yaml
[ -f "$CONFIG" ] || CONFIG=configs/dead_reckoning.yaml
"$BIN" run --config "$CONFIG" --dataset "$OUT/dataset" --out "$OUT/run"
"$BIN" eval --dataset "$OUT/dataset" --run "$OUT/run" --out "$OUT/run/report.json"
"$BIN" plot --dataset "$OUT/dataset" --run "$OUT/run" --out "$OUT/plot.png"
echo "demo: wrote $OUT/dataset, $OUT/run (report.json) and $OUT/plot.png (pipeline: $CONFIG)"
