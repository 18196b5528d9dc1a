#!/usr/bin/env bash
# Installs the Debian 12 packages MVP-SLAM needs, and only those that are missing.
# Idempotent: a second run installs nothing and prints "all dependencies present".
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build ccache pkg-config git
  libeigen3-dev libceres-dev libsuitesparse-dev libgoogle-glog-dev libgflags-dev
  libopencv-dev libopengv-dev libgeographiclib-dev
  libyaml-cpp-dev libspdlog-dev libfmt-dev libcli11-dev nlohmann-json3-dev
  libdxflib-dev libembree-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libsqlite3-dev libzstd-dev liblz4-dev libzip-dev
  python3
  python3-onnx  # the segmenter tests write a tiny ONNX model with it
  python3-yaml  # scripts/vio_benchmark.py reads the suite file
)

# `--fuzz` adds what `make fuzz` needs (clang with the libFuzzer runtime).
if [ "${1:-}" = "--fuzz" ]; then
  PACKAGES+=(clang-14 libclang-rt-14-dev)
fi

missing=()
for pkg in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all dependencies present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install_deps: installing ${missing[*]}"
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "install_deps: done"
