#!/usr/bin/env bash
# Installs everything benthic needs from Debian 12's packages. Idempotent: when every package is
# already installed it does nothing (no apt-get update) and returns in well under a second.
# Run as root (or with sudo available). Usage: tools/setup.sh [--print]  (--print lists the packages)
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git ca-certificates
  # /usr/bin/time, for the benchmarks' wall time and peak memory
  time
  # libraries named in docs/architecture.md
  libopencv-dev libceres-dev libeigen3-dev libcgal-dev libopenmesh-dev libflann-dev
  libopenimageio-dev openimageio-tools libsqlite3-dev sqlite3 libtbb-dev libcli11-dev
  libspdlog-dev nlohmann-json3-dev libyaml-cpp-dev libboost-dev libgtest-dev libgmock-dev libbenchmark-dev
  libembree-dev libopen3d-dev libmaxflow-dev
  # Imath's CMake config (pulled in by OpenImageIO) names its Python bindings
  python3-imath
  # the real COLMAP client (CPU build), used by tests and benchmarks as a peer
  colmap
  # clang and its libFuzzer runtime: the fuzz targets (benchmarks/fuzz/run.sh)
  clang-14 libclang-rt-14-dev
  # a real browser: tests/e2e/run_cli_test.cc loads benthic-run's report in headless Chromium
  chromium
)

if [[ "${1:-}" == "--print" ]]; then
  printf '%s\n' "${packages[@]}"
  exit 0
fi

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "setup: all ${#packages[@]} packages are installed"
  exit 0
fi

sudo=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "setup: not root and no sudo; install as root: ${missing[*]}" >&2; exit 2; }
  sudo=(sudo)
fi

echo "setup: installing ${#missing[@]} missing packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -q
"${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "setup: done"
