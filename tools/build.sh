#!/usr/bin/env bash
# Configures and builds benthic in Release into build/ (used by demo.sh and test.sh).
# Usage: tools/build.sh [TARGET ...]   (default: everything, tests included)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=${BENTHIC_JOBS:-$(nproc)}
generator=()
command -v ninja >/dev/null && [[ ! -f "$root/build/Makefile" ]] && generator=(-G Ninja)
cmake -S "$root" -B "$root/build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build "$root/build" --parallel "$jobs" "${targets[@]}"
