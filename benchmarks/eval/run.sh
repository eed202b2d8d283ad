#!/usr/bin/env bash
# benthic-eval speed.
#
#   benchmarks/eval/run.sh
#
# 1. The distance step alone (bench_eval): 1 000 000 model samples against a 1 002 528-triangle
#    terrain, with 2 threads and with 1; also PLY reading, the manifold check and ICP on 50 000
#    points.
# 2. The whole tool on a benthic-synth tank (gt/mesh.ply: 1 165 290 triangles) against itself
#    with 1 000 000 samples on each side (its 584 268 vertices + 415 732 area samples), from
#    reading to the last report, with the time of every step (--log-level debug).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
"$root/tools/setup.sh" >/dev/null
"$root/tools/build.sh" benthic-tools bench_eval >/dev/null
bin="$root/build/tools"
out="$root/build/benchmarks/eval"
mkdir -p "$out"
echo "benthic-eval benchmark, commit $(git -C "$root" rev-parse --short HEAD), $(nproc) cores"
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"

for threads in 2 1; do
  echo "--- bench_eval --threads $threads"
  "$root/build/benchmarks/bench_eval" --threads "$threads" --scratch "$out"
done

survey="$out/tank"
"$bin/benthic-synth" --scene tank --rig highend --scale 0.25 --frames 4 --out "$survey" --force \
  --progress none --log-level warn
echo "--- benthic-eval, tank ground truth against itself, 1 M samples per side, 2 threads"
start=$(date +%s.%N)
"$bin/benthic-eval" --model "$survey/gt/mesh.ply" --gt "$survey/gt/mesh.ply" --out "$out/eval" \
  --samples 415732 --threads 2 --force --progress none --log-level debug 2>&1 | grep -E "eval:|mean"
echo "wall: $(echo "$(date +%s.%N) - $start" | bc) s"
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
