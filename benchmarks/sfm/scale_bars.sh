#!/usr/bin/env bash
# benthic-sfm --scale-bars: the low-cost rig's scale error without and with scale bars.
#
#   benchmarks/sfm/scale_bars.sh        (about 5 minutes on 2 cores; results in
#                                        build/benchmarks/sfm-scale-bars/, the table on stdout)
#   SCALE=1 FRAMES=80 benchmarks/sfm/scale_bars.sh   (a larger survey)
#
# benthic-synth renders the tank with the low-cost rig and two scale bars (--scale-bars 2);
# its calibration.yaml has a baseline 1 % long (and focal lengths, principal points, k1 and the
# rig's rotation off by calibration-sized errors: synth/rig_preset.cc), gt/true_calibration.yaml
# is the truth. A second render with --scale-bar-noise 0.5 gives the same images with clicks of
# 0.5 px noise. The survey is matched once (stereo frames and both images across frames,
# --all-images, sequential pairs) with each calibration; then benthic-sfm runs without bars,
# with both bars (exact and noisy observations) and with the first bar only. The scale is
# measured two ways: the similarity that maps the model's camera centres onto gt/poses.txt's
# (bench_sfm; "scale" is gt = scale * model, so a model 1 % too large gives 0.990), and
# benthic-eval's ICP with a free scale of the sparse points onto gt/mesh.ply (--init poses
# --scale free: metrics.json's alignment.scale).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
bin=${BIN:-$root/build/tools}
bench=${BENCH:-$root/build/benchmarks/bench_sfm}
out="$root/build/benchmarks/sfm-scale-bars"
scale=${SCALE:-0.5}
frames=${FRAMES:-20}
threads=2
quiet=(--progress none --log-level warn)
mkdir -p "$out"
echo "benthic-sfm --scale-bars benchmark, commit $(git -C "$root" rev-parse --short HEAD), tank," \
     "lowcost rig, --scale $scale --frames $frames --scale-bars 2, $threads threads"

survey="$out/survey" noisy="$out/survey-noisy"
synth=(--scene tank --rig lowcost --scale "$scale" --frames "$frames" --scale-bars 2 --force)
"$bin/benthic-synth" "${synth[@]}" --out "$survey" "${quiet[@]}"
"$bin/benthic-synth" "${synth[@]}" --scale-bar-noise 0.5 --out "$noisy" "${quiet[@]}"
# The first bar only: the file up to the second bar's entry.
awk '/^  - id: "2"/ { exit } { print }' "$survey/scale_bars.yaml" >"$out/bar1.yaml"

prepare() {  # PROJECT CALIBRATION
  rm -rf "$1"
  "$bin/benthic-init" --project "$1" --left "$survey/left" --right "$survey/right" \
    --calibration "$2" "${quiet[@]}"
  "$bin/benthic-colour" --project "$1" --threads $threads "${quiet[@]}"
  "$bin/benthic-features" --project "$1" --threads $threads --contrast-threshold 0.02 "${quiet[@]}"
  "$bin/benthic-match" --project "$1" --threads $threads --all-images --pairs sequential \
    --overlap 10 "${quiet[@]}"
}
prepare "$out/given" "$survey/calibration.yaml"
prepare "$out/true" "$survey/gt/true_calibration.yaml"

json() {  # FILE EXPRESSION: a number from a JSON file
  python3 -c "import json, sys; d = json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"
}

row() {  # LABEL PROJECT [SFM-ARGS...]
  local label=$1 p=$2; shift 2
  "$bin/benthic-sfm" --project "$p" --force --threads $threads "$@" "${quiet[@]}"
  cp -r "$p/sparse" "$out/sparse-${label// /-}"
  local cams fitted="" icp
  cams=$("$bench" "$p/sparse" "$survey" | awk -F' [|] ' '{ print $1 " | " $5 " | " $6 }')
  if [[ $# -gt 0 ]]; then
    fitted=$(json "$p/sparse/statistics.json" "'%.6f' % d['scale_bars']['scale']")
  fi
  "$bin/benthic-eval" --model "$p/sparse/points3D.txt" --gt "$survey/gt/mesh.ply" --init poses \
    --scale free --out "$out/eval-${label// /-}" --force "${quiet[@]}"
  icp=$(json "$out/eval-${label// /-}/metrics.json" "'%.5f' % d['alignment']['scale']")
  local baseline
  baseline=$(json "$p/sparse/statistics.json" "'%.5f' % d['rig_baseline_m']")
  echo "| $label | $cams | $icp | $baseline | $fitted |"
}

echo
echo "| run | cameras | similarity RMSE (mm) | camera-centre scale | ICP scale (sparse points) | rig baseline in the model (m) | bars' fitted scale |"
echo "|---|---|---|---|---|---|---|"
row "given calibration, no bars" "$out/given"
row "given calibration, 2 bars" "$out/given" --scale-bars "$survey/scale_bars.yaml"
row "given calibration, 2 bars, 0.5 px noise" "$out/given" --scale-bars "$noisy/scale_bars.yaml"
row "given calibration, bar 1 only" "$out/given" --scale-bars "$out/bar1.yaml"
row "true calibration, no bars" "$out/true"
row "true calibration, 2 bars" "$out/true" --scale-bars "$survey/scale_bars.yaml"
