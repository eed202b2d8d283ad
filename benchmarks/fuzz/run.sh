#!/usr/bin/env bash
# Runs each fuzz target (fuzz/) with libFuzzer for a set time and prints, per target, the
# processor time it had, the executions, the corpus it grew and any crash it found.
#
#   benchmarks/fuzz/run.sh                  every target, FUZZ_SECONDS (1800) each
#   FUZZ_SECONDS=60 benchmarks/fuzz/run.sh ply obj
#
# Builds the targets with clang-14 (-fsanitize=fuzzer,address,undefined) in build-fuzz/, writes
# the seeds with fuzz_make_seeds (plus ../shared/data's calibration files when present), and runs
# FUZZ_JOBS (nproc) targets at a time, each one process. The corpus each grows is kept in
# build-fuzz/corpus/<target>/ and reused by the next run; crashes go to
# build-fuzz/crashes/<target>/ (copy a fixed one into fuzz/regressions/<target>/ so ctest replays
# it). The summary is build-fuzz/summary.md; benchmarks/fuzz/RESULTS.md records the runs.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
"$root/tools/setup.sh"
build="$root/build-fuzz"
seconds=${FUZZ_SECONDS:-1800}
jobs=${FUZZ_JOBS:-$(nproc)}
all=(ply obj colmap_model calibration config image_probe)
targets=("$@")
[[ ${#targets[@]} -eq 0 ]] && targets=("${all[@]}")
for t in "${targets[@]}"; do
  [[ " ${all[*]} " == *" $t "* ]] || { echo "run.sh: unknown target '$t' (one of: ${all[*]})" >&2; exit 2; }
done

generator=()
command -v ninja >/dev/null && [[ ! -f "$build/Makefile" ]] && generator=(-G Ninja)
cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++-14 -DBENTHIC_FUZZ=ON -DBENTHIC_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" --parallel "$(nproc)" --target fuzz
"$build/fuzz/fuzz_make_seeds" "$build/seeds" "$root/../shared/data"

# One target: libFuzzer for $seconds with its grown corpus first and the seeds beside it.
# The inputs are small files; 64 KB covers every seed and what grows from them.
run_one() {
  local t=$1
  mkdir -p "$build/corpus/$t" "$build/crashes/$t" "$build/logs"
  local log="$build/logs/$t.log"
  /usr/bin/time -f "cpu %U %S" -o "$build/logs/$t.time" \
    "$build/fuzz/fuzz_$t" "$build/corpus/$t" "$build/seeds/$t" \
      -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=4096 -timeout=30 \
      -print_final_stats=1 -artifact_prefix="$build/crashes/$t/" >"$log" 2>&1 || true
}

# Leaks inside Debian's libraries that benthic cannot free (tools/sanitize-leaks.supp).
export LSAN_OPTIONS="suppressions=$root/tools/sanitize-leaks.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
# The targets write each input to a file (the readers take paths): in memory when possible.
[[ -z "${TMPDIR:-}" && -d /dev/shm ]] && export TMPDIR=/dev/shm
echo "fuzzing ${targets[*]} for ${seconds} s each, $jobs at a time; logs in $build/logs/"
running=0
for t in "${targets[@]}"; do
  run_one "$t" &
  running=$((running + 1))
  if ((running >= jobs)); then wait -n; running=$((running - 1)); fi
done
wait

{
  echo "| target | CPU s | executions | exec/s | corpus | crashes | slow inputs |"
  echo "|---|---:|---:|---:|---:|---:|---:|"
  for t in "${targets[@]}"; do
    log="$build/logs/$t.log"
    read -r _ user sys < <(grep "^cpu" "$build/logs/$t.time") || { user=0; sys=0; }
    execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
    rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
    corpus=$(find "$build/corpus/$t" -type f | wc -l)
    # libFuzzer's slow-unit-* files are inputs over 10 s, not findings: counted apart.
    crashes=$(find "$build/crashes/$t" -type f ! -name 'slow-unit-*' | wc -l)
    slow=$(find "$build/crashes/$t" -type f -name 'slow-unit-*' | wc -l)
    printf "| %s | %.0f | %s | %s | %s | %s | %s |\n" "$t" "$(awk -v u="$user" -v s="$sys" "BEGIN{print u+s}")" \
      "${execs:-0}" "${rate:-0}" "$corpus" "$crashes" "$slow"
  done
} | tee "$build/summary.md"
if find "$build/crashes" -type f ! -name 'slow-unit-*' | grep -q .; then
  echo "crashes found: $build/crashes/ (each target's log in $build/logs/ has the report)"
fi
