#!/usr/bin/env bash
# Runs each fuzz target for a bounded time on a scratch copy of its seed corpus. Exit status is non-zero
# when a target finds a crash (libFuzzer then leaves the input as crash-* in BUILD_DIR/fuzz-artifacts).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD_DIR=$(cd "${1:-build-fuzz}" && pwd)
SECONDS_PER_TARGET=${2:-30}
mkdir -p "$BUILD_DIR/fuzz-artifacts"
for target in fuzz_dxf_loader:dxf fuzz_plan_sidecar:sidecar; do
  name=${target%%:*}
  corpus=${target##*:}
  work="$BUILD_DIR/fuzz-corpus/$corpus"
  mkdir -p "$work"
  cp -n "$ROOT/fuzz/corpus/$corpus"/* "$work"/ 2>/dev/null || true
  dict=()
  if [ -f "$ROOT/fuzz/$corpus.dict" ]; then dict=("-dict=$ROOT/fuzz/$corpus.dict"); fi
  echo "fuzz: $name for ${SECONDS_PER_TARGET}s"
  "$BUILD_DIR/bin/$name" -max_total_time="$SECONDS_PER_TARGET" -timeout=20 -rss_limit_mb=2560 -max_len=65536 \
    -artifact_prefix="$BUILD_DIR/fuzz-artifacts/" "${dict[@]}" "$work"
done
echo "fuzz: no crashes"
