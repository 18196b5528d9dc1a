#!/usr/bin/env bash
# `make demo`: simulate a short sequence on the built-in synthetic site, run the full pipeline, evaluate
# and plot. Everything is written under build/demo/. Needs only the repository.
set -euo pipefail
BUILD_DIR=${1:-build}
cd "$(dirname "$0")/.."
BIN="$BUILD_DIR/bin/mvp_slam"
OUT="$BUILD_DIR/demo"
mkdir -p "$OUT"

"$BIN" simulate --scenario configs/scenarios/demo.yaml --out "$OUT/dataset"
CONFIG=configs/full.yaml
"$BIN" run --config "$CONFIG" --dataset "$OUT/dataset" --out "$OUT/run"
"$BIN" eval --dataset "$OUT/dataset" --run "$OUT/run" --out "$OUT/run/report.json"
"$BIN" plot --dataset "$OUT/dataset" --run "$OUT/run" --out "$OUT/plot.png"
echo "demo: wrote $OUT/dataset, $OUT/run (report.json) and $OUT/plot.png (pipeline: $CONFIG)"
