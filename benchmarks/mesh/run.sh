#!/usr/bin/env bash
# benthic-mesh on exact inputs: points sampled from benthic-synth's tank gt/mesh.ply (2 mm
# spacing, 1 mm Gaussian noise along the normal, the spacing as each point's scale), meshed by
# benthic-mesh and by `colmap poisson_mesher` on the same cloud, both scored by the same
# benthic-eval command against the same mesh; then the time and peak memory of benthic-mesh at
# 1 and 4 million points (16 million with SIZES="1 4 16").
#
#   benchmarks/mesh/run.sh                  (results in build/benchmarks/mesh/, summary on stdout)
#   METHODS="poisson" benchmarks/mesh/run.sh   (benthic-mesh's methods to run; default both)
#   SIZES="1 4 16" benchmarks/mesh/run.sh   (the scaling runs, millions of points; "" for none)
#   SPACING=0.004 OUT=build/benchmarks/mesh-4mm benchmarks/mesh/run.sh   (the side by side at
#                                           another spacing, into another folder)
#   BENTHIC_PEERS=/opt/peers benchmarks/mesh/run.sh   (also MVE's fssrecon + meshclean from
#                                           $BENTHIC_PEERS/bin against --method fssr)
#
# Open3D's Poisson (and colmap's) runs on OpenMP; OMP_WAIT_POLICY=passive keeps its waiting
# threads from spinning on a machine shared with other work (both tools get the same).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
"$root/tools/build.sh" benthic-synth benthic-init benthic-mesh benthic-eval bench_mesh >/dev/null
bin="$root/build/tools"
bench="$root/build/benchmarks/bench_mesh"
out=$(realpath -m "${OUT:-$root/build/benchmarks/mesh}")
spacing=${SPACING:-0.002}
threads=${THREADS:-2}
methods=${METHODS:-poisson fssr}
sizes=${SIZES-1 4}
quiet=(--progress none --log-level warn)
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
mkdir -p "$out"
echo "benthic mesh benchmark, commit $(git -C "$root" rev-parse --short HEAD), $(nproc) cores, $threads threads"

# Runs a command under /usr/bin/time; prints "wall_s cpu_s peak_GB".
measure() {  # LOG COMMAND...
  local log=$1; shift
  /usr/bin/time -f "%e %U %S %M" -o "$out/time.txt" "$@" >"$log" 2>&1 || { echo "failed: $* (see $log)" >&2; return 1; }
  awk '{ printf "%.1f %.1f %.2f", $1, $2 + $3, $4 / 1048576 }' "$out/time.txt"
}

# The wall time of each step of a run, from its --progress jsonl lines.
steps() {  # LOG
  python3 -c 'import json,sys
for l in open(sys.argv[1]):
    if l.startswith("{"):
        e = json.loads(l)
        if e["done"] == e["total"]: print("    step %-40s %7.1f s" % (e["step"], e["elapsed_s"]))' "$1"
}

# The model against the truth: mean, P95 and max model -> truth (mm), F-score at 5 mm.
score() {  # NAME MODEL
  "$bin/benthic-eval" --model "$2" --gt "$gt" --out "$out/eval-$1" --force --init identity \
    --icp=false --crop none --thresholds 5 "${quiet[@]}" --threads $threads
  python3 -c 'import json,sys; m=json.load(open(sys.argv[1])); t=m["model_to_gt"]; f=m["thresholds"][0]
print("mean %.3f mm, P95 %.3f mm, max %.1f mm, F@5mm %.4f (accuracy %.4f, completeness %.4f)" % (1e3*t["mean"], 1e3*t["p95"], 1e3*t["max"], f["f_score"], f["accuracy"], f["completeness"]))' "$out/eval-$1/metrics.json"
}

# The survey (only its gt/mesh.ply is used) and a project for benthic-mesh to write into.
survey="$out/tank"
[[ -f "$survey/gt/mesh.ply" ]] || "$bin/benthic-synth" --scene tank --frames 2 --scale 0.25 --out "$survey" --force "${quiet[@]}"
gt="$survey/gt/mesh.ply"
project="$out/project"
[[ -f "$project/database.db" ]] || "$bin/benthic-init" --project "$project" --left "$survey/left" \
  --right "$survey/right" --calibration "$survey/calibration.yaml" "${quiet[@]}"

# cloud NAME SAMPLING...: the exact input (bench_mesh's --spacing S or --count N).
cloud() {
  local name=$1; shift
  [[ -f "$out/$name.ply" ]] || "$bench" --mesh "$gt" "$@" --noise 0.001 --seed 1 --out "$out/$name.ply" >"$out/$name.txt"
  echo "$out/$name.ply"
}

echo "== exact input: the tank's gt/mesh.ply at $spacing m spacing, 1 mm noise along the normal"
input=$(cloud "cloud-$spacing" --spacing "$spacing")
echo "  $(cat "$out/cloud-$spacing.txt")"
for method in $methods; do
  t=$(measure "$out/mesh-$method.log" "$bin/benthic-mesh" --project "$project" --points "$input" \
        --method "$method" --threads $threads --force --progress jsonl)
  echo "  benthic-mesh --method $method: wall/cpu/peak $t s/s/GB"
  echo "    $(grep -o 'mesh: [a-z]*: .*' "$out/mesh-$method.log" | head -1)"
  steps "$out/mesh-$method.log"
  cp "$project/mesh/mesh.ply" "$out/benthic-$method.ply"
  echo "    $(score "benthic-$method" "$out/benthic-$method.ply")"
done

# The peer on the same cloud: COLMAP's screened Poisson (Kazhdan's code), at the depth
# benthic-mesh chose, trimmed with its default (TRIMS="10 7" tries others).
depth=$(grep -o 'at depth [0-9]*' "$out/mesh-poisson.log" | head -1 | awk '{ print $3 }')
if command -v colmap >/dev/null; then
  for trim in ${TRIMS:-10}; do
    t=$(measure "$out/colmap-trim$trim.log" colmap poisson_mesher --input_path "$input" \
          --output_path "$out/colmap-poisson-trim$trim.ply" --PoissonMeshing.depth "${depth:-12}" \
          --PoissonMeshing.trim $trim --PoissonMeshing.num_threads $threads)
    echo "  colmap poisson_mesher (depth ${depth:-12}, trim $trim): wall/cpu/peak $t s/s/GB"
    echo "    $(score "colmap-trim$trim" "$out/colmap-poisson-trim$trim.ply")"
  done
else
  echo "  colmap: not installed, skipped"
fi

peers=${BENTHIC_PEERS:-}
if [[ -z "$peers" ]]; then
  echo "  MVE fssrecon + meshclean: skipped (BENTHIC_PEERS is not set: MVE is not a Debian package)"
elif [[ ! -x "$peers/bin/fssrecon" || ! -x "$peers/bin/meshclean" ]]; then
  echo "  MVE fssrecon + meshclean: skipped (not in $peers/bin)"
else
  t=$(measure "$out/fssrecon.log" "$peers/bin/fssrecon" "$input" "$out/mve-fssr.ply")
  t2=$(measure "$out/meshclean.log" "$peers/bin/meshclean" -t10 -c10000 "$out/mve-fssr.ply" "$out/mve-fssr-clean.ply")
  echo "  MVE fssrecon: wall/cpu/peak $t s/s/GB; meshclean $t2"
  echo "    $(score mve-fssr "$out/mve-fssr-clean.ply")"
fi

# Scaling: the same surface sampled to N million points (spacing sqrt(area / N)).
for n in $sizes; do
  input=$(cloud "cloud-${n}M" --count $((n * 1000000)))
  for method in $methods; do
    t=$(measure "$out/mesh-$method-${n}M.log" "$bin/benthic-mesh" --project "$project" \
          --points "$input" --method "$method" --threads $threads --force --progress jsonl)
    echo "  $(cut -d, -f1 "$out/cloud-${n}M.txt"), --method $method: wall/cpu/peak $t s/s/GB; $(grep -o 'wrote [0-9]* vertices, [0-9]* faces' "$out/mesh-$method-${n}M.log" | head -1)"
  done
done
