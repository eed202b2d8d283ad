#!/usr/bin/env bash
# FSSR (benthic's own, include/benthic/mesh/fssr.h) on clouds sampled from benthic-synth's tank
# ground truth: time, processor time and peak memory of bench_fssr (read the cloud, reconstruct,
# write the mesh), and the mesh against the part of the truth that was sampled (benthic-eval, no
# alignment: --icp=false).
#
#   benchmarks/mesh/run_fssr.sh                 (about 15 minutes on 2 cores; results in
#                                                build/benchmarks/mesh/, the summary on stdout)
#   CASES="crop full" benchmarks/mesh/run_fssr.sh   (only these cases; default "crop full dense")
#   BENTHIC_PEERS=/opt/peers benchmarks/mesh/run_fssr.sh   (also MVE's fssrecon + meshclean from
#                                                $BENTHIC_PEERS/bin on the crop, the same cloud
#                                                with the scale as MVE's `value`; about 35
#                                                processor-minutes)
#
# Cases (bench_fssr sample, seed 1: points uniform by area, Gaussian noise along the true normal,
# the true normal, a fixed scale; the issue's exact input is 2 mm spacing with 1 mm noise):
#   crop   the faces with x < 0.3 m: 5.2 m^2, 2 mm spacing, scale 2 mm, 1 mm noise (1.3 M points)
#   full   the whole tank: 15.1 m^2, 2 mm spacing, scale 2 mm, 1 mm noise (3.8 M points)
#   dense  the whole tank at 1 mm spacing, scale 1 mm, 0.5 mm noise (15.1 M points: the scaling)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
"$root/tools/setup.sh" >/dev/null
"$root/tools/build.sh" benthic-synth benthic-init benthic-mesh benthic-eval bench_fssr >/dev/null
bin="$root/build/tools"
bench="$root/build/benchmarks/bench_fssr"
out="$root/build/benchmarks/mesh"
threads=2
cases=${CASES:-crop full dense}
quiet=(--progress none --log-level warn)
mkdir -p "$out"
echo "benthic FSSR benchmark, commit $(git -C "$root" rev-parse --short HEAD), $(nproc) cores, $threads threads"
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"

# Runs a command under /usr/bin/time; prints "wall_s cpu_s peak_GB".
measure() {  # LOG COMMAND...
  local log=$1; shift
  /usr/bin/time -f "%e %U %S %M" -o "$out/time.txt" "$@" >"$log" 2>&1 || { echo "failed: $* (see $log)" >&2; return 1; }
  awk '{ printf "%.1f %.1f %.2f\n", $1, $2 + $3, $4 / 1048576 }' "$out/time.txt"
}

# Mean, P95 and max model -> truth (mm), F@5mm, from a benthic-eval folder.
scores() {
  python3 -c "import json,sys; m=json.load(open(sys.argv[1]+'/metrics.json')); d=m['model_to_gt']; \
f=[t['f_score'] for t in m['thresholds'] if abs(t['threshold_m']-0.005)<1e-9][0]; \
print('%8.2f %8.2f %8.2f %7.3f' % (1e3*d['mean'], 1e3*d['p95'], 1e3*d['max'], f))" "$1"
}

evaluate() {  # MODEL GT DIR
  "$bin/benthic-eval" --model "$1" --gt "$2" --out "$3" --icp=false --threads $threads --force "${quiet[@]}" >/dev/null
  scores "$3"
}

survey="$out/tank"
[[ -f "$survey/gt/mesh.ply" ]] || "$bin/benthic-synth" --scene tank --rig highend --scale 0.25 --frames 2 \
  --out "$survey" --force "${quiet[@]}"

# A project for benthic-mesh --points (the whole stage: FSSR, then cleaning and the attributes).
project="$out/project"
[[ -f "$project/database.db" ]] || "$bin/benthic-init" --project "$project" --left "$survey/left" \
  --right "$survey/right" --calibration "$survey/calibration.yaml" "${quiet[@]}"

printf "%-6s %9s %8s %8s %8s %8s %8s %8s %8s %7s\n" case points wall_s cpu_s peak_GB GB/Mpt mean_mm p95_mm max_mm F@5mm
for c in $cases; do
  case $c in
    crop) args=(--x-max 0.3) ;;
    full) args=() ;;
    dense) args=(--spacing 0.001 --scale 0.001 --noise 0.0005) ;;
    *) echo "unknown case $c" >&2; exit 2 ;;
  esac
  dir="$out/$c"
  points=$("$bench" sample --gt "$survey/gt/mesh.ply" --out "$dir" "${args[@]}" | awk '/^points/ {print $2}')
  read -r wall cpu peak < <(measure "$dir/fssr.log" "$bench" run --cloud "$dir/cloud.ply" --out "$dir/fssr.ply" --threads $threads)
  per=$(awk -v p="$peak" -v n="$points" 'BEGIN { printf "%.2f", p / (n / 1e6) }')
  printf "%-6s %9s %8s %8s %8s %8s %s\n" "$c" "$points" "$wall" "$cpu" "$peak" "$per" "$(evaluate "$dir/fssr.ply" "$dir/gt.ply" "$dir/eval")"
  grep -E "_s |faces|corners|leaves" "$dir/fssr.log" | tr '\n' ' ' | sed 's/^/       steps: /'; echo
  if [[ $c != dense ]]; then  # benthic-mesh --method fssr: the same, then cleaned
    read -r wall cpu peak < <(measure "$dir/benthic-mesh.log" "$bin/benthic-mesh" --project "$project" \
      --points "$dir/cloud.ply" --method fssr --threads $threads --force --log-level info --progress none)
    printf "%-6s %9s %8s %8s %8s %8s %s\n" "+clean" "$points" "$wall" "$cpu" "$peak" "-" \
      "$(evaluate "$project/mesh/mesh.ply" "$dir/gt.ply" "$dir/eval-mesh")"
  fi
  if [[ $c == crop && -n "${BENTHIC_PEERS:-}" ]]; then
    read -r wall cpu peak < <(OMP_NUM_THREADS=$threads measure "$dir/fssrecon.log" "$BENTHIC_PEERS/bin/fssrecon" "$dir/cloud-mve.ply" "$dir/mve-fssr.ply")
    read -r cwall ccpu cpeak < <(measure "$dir/meshclean.log" "$BENTHIC_PEERS/bin/meshclean" "$dir/mve-fssr.ply" "$dir/mve-clean.ply")
    printf "%-6s %9s %8s %8s %8s %8s %s\n" "MVE" "$points" "$wall" "$cpu" "$peak" "-" "$(evaluate "$dir/mve-clean.ply" "$dir/gt.ply" "$dir/eval-mve")"
    echo "       fssrecon then meshclean (wall $cwall s, cpu $ccpu s, peak $cpeak GB)"
  elif [[ $c == crop ]]; then
    echo "       MVE skipped: set BENTHIC_PEERS to a folder with bin/fssrecon and bin/meshclean"
  fi
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
