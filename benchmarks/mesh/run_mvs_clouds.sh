#!/usr/bin/env bash
# benthic-mesh on benthic-mvs's own clouds: each method on the fused cloud of the mvs benchmark's
# tank projects (both rigs), scored like the clouds themselves (benthic-mvs's benchmark: benthic-eval
# with the poses' alignment, the scale held, F-scores over the ground truth the cameras saw).
# Needs benchmarks/mvs/run.sh first (its projects in build/benchmarks/mvs/).
#
#   benchmarks/mesh/run_mvs_clouds.sh            (about 20 minutes on 2 cores)
#   SURVEYS="tank-lowcost" benchmarks/mesh/run_mvs_clouds.sh
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
bin="$root/build/tools"
mvs="$root/build/benchmarks/mvs"
out="$root/build/benchmarks/mesh/mvs-clouds"
threads=2
quiet=(--progress none --log-level warn)
export OMP_WAIT_POLICY=passive
mkdir -p "$out"
echo "benthic-mesh on benthic-mvs's clouds, commit $(git -C "$root" rev-parse --short HEAD), $(nproc) cores, $threads threads"

measure() {  # LOG COMMAND...: prints "wall_s cpu_s peak_GB"
  local log=$1; shift
  /usr/bin/time -f "%e %U %S %M" -o "$out/time.txt" "$@" >"$log" 2>&1 || { echo "failed: $* (see $log)" >&2; return 1; }
  awk '{ printf "%.1f %.1f %.2f", $1, $2 + $3, $4 / 1048576 }' "$out/time.txt"
}

score() {  # SURVEY MODEL NAME: the table row of benthic-eval's table.md
  "$bin/benthic-eval" --model "$2" --gt "$mvs/$1/gt/mesh.ply" --out "$out/eval-$3" --force \
    --init poses --model-poses "$mvs/$1-project/dense/sparse/images.txt" --gt-visible \
    --label "$3" "${quiet[@]}" --threads $threads
  tail -n 1 "$out/eval-$3/table.md"
}

for s in ${SURVEYS:-tank-highend tank-lowcost}; do
  p="$mvs/$s-project"
  [[ -f "$p/dense/fused.ply" ]] || { echo "$s: no $p/dense/fused.ply (run benchmarks/mvs/run.sh)"; continue; }
  points=$(head -c 2000 "$p/dense/fused.ply" | grep -a -m1 "element vertex" | awk '{print $3}')
  engine=$(head -c 2000 "$p/dense/fused.ply" | grep -a -m1 "^comment benthic-mvs" | sed 's/comment //')
  echo
  echo "== $s: $points points ($engine)"
  head -n 2 "$mvs/eval-$s-stereo/table.md" 2>/dev/null | head -n 2
  echo "$(score "$s" "$p/dense/fused.ply" "$s-cloud")  (the cloud itself)"
  for method in poisson fssr; do
    t=$(measure "$out/$s-$method.log" "$bin/benthic-mesh" --project "$p" --method "$method" \
        --threads $threads --force --log-level info --progress none)
    cp "$p/mesh/mesh.ply" "$out/$s-$method.ply"
    echo "$(score "$s" "$out/$s-$method.ply" "$s-$method")  wall/cpu/peak $t s/s/GB"
  done
done
