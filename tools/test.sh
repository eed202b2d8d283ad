#!/usr/bin/env bash
# Installs what is missing, builds in Release into build/, and runs the whole test suite.
# Extra arguments go to ctest, e.g. tools/test.sh -R core/ --output-on-failure
#   tools/test.sh --sanitize [ctest args]   the same suite built with AddressSanitizer and
#   UndefinedBehaviorSanitizer in build-sanitize/ (docs/reliability.md): any report fails its test.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build"
build_args=()
timeout=600
if [[ "${1:-}" == "--sanitize" ]]; then
  shift
  build="$root/build-sanitize"
  build_args=(--sanitize)
  timeout=1800
  # A report ends the process with a failing exit code; leaks are reported too, except those of
  # Debian's uninstrumented libraries listed in tools/sanitize-leaks.supp.
  export ASAN_OPTIONS="abort_on_error=0:detect_leaks=1:halt_on_error=1:exitcode=99${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:exitcode=98${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
  export LSAN_OPTIONS="suppressions=$root/tools/sanitize-leaks.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
fi
"$root/tools/setup.sh"
"$root/tools/build.sh" "${build_args[@]}"
cd "$build"
ctest --output-on-failure --timeout "$timeout" -j "${BENTHIC_TEST_JOBS:-$(nproc)}" "$@"
