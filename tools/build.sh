#!/usr/bin/env bash
# Configures and builds benthic in Release into build/ (used by demo.sh and test.sh).
# Usage: tools/build.sh [--sanitize] [TARGET ...]   (default: everything, tests included)
#   --sanitize  AddressSanitizer + UndefinedBehaviorSanitizer, RelWithDebInfo, in build-sanitize/
#               without the benchmark harnesses (cmake/BenthicSanitizers.cmake; tools/test.sh
#               --sanitize runs the suite on it)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=${BENTHIC_JOBS:-$(nproc)}
build="$root/build"
settings=(-DCMAKE_BUILD_TYPE=Release)
if [[ "${1:-}" == "--sanitize" ]]; then
  shift
  build="$root/build-sanitize"
  settings=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DBENTHIC_SANITIZE=ON -DBENTHIC_BUILD_BENCHMARKS=OFF)
fi
generator=()
command -v ninja >/dev/null && [[ ! -f "$build/Makefile" ]] && generator=(-G Ninja)
cmake -S "$root" -B "$build" "${generator[@]}" "${settings[@]}"
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build "$build" --parallel "$jobs" "${targets[@]}"
