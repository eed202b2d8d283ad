#!/usr/bin/env bash
# Installs what is missing, builds in Release into build/, and runs the whole test suite.
# Extra arguments go to ctest, e.g. tools/test.sh -R core/ --output-on-failure
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/tools/setup.sh"
"$root/tools/build.sh"
cd "$root/build"
ctest --output-on-failure --timeout 600 -j "${BENTHIC_TEST_JOBS:-$(nproc)}" "$@"
