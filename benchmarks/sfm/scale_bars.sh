#!/usr/bin/env bash
# benthic-sfm --scale-bars: the low-cost rig's scale error without and with scale bars.
#
#   benchmarks/sfm/scale_bars.sh        (about 5 minutes on 2 cores; results in
#                                        build/benchmarks/sfm-scale-bars/, the table on stdout)
#   SCALE=1 FRAMES=80 benchmarks/sfm/scale_bars.sh   (a larger survey)
#   REUSE=1 benchmarks/sfm/scale_bars.sh   (the surveys and matched projects of an earlier run:
#                                          only benthic-sfm and the measures run again)
#
# benthic-synth renders the tank with the low-cost rig and four scale bars (--scale-bars 4: the
# first two are the bars --scale-bars 2 lays, the other two lie on the diagonals); its
# calibration.yaml has a baseline 1 % long (and focal lengths, principal points, k1 and the
# rig's rotation off by calibration-sized errors: synth/rig_preset.cc), gt/true_calibration.yaml
# is the truth. A second render with --scale-bar-noise 0.5 gives the same images with clicks of
# 0.5 px noise. The survey is matched once (stereo frames and both images across frames,
# --all-images, sequential pairs) with each calibration; then benthic-sfm runs without bars,
# with bars 1 and 2 (exact and noisy observations) and with bar 1 only, with and without
# --refine-rig. The scale is measured two ways:
#  - camera centres: the similarity that maps the model's camera centres onto gt/poses.txt's
#    (bench_sfm; "scale" is gt = scale * model, so a model 1 % too large gives 0.990);
#  - held-out bars: bars 3 and 4, not used by the fit, measured in the same model (a second
#    benthic-sfm run with the same options and only bars 3 and 4, whose statistics.json has
#    their lengths in the model before scaling; benthic-sfm is deterministic): the mean of
#    fitted scale * model length / true length - 1, in percent: the scale error of the
#    structure on the board, where the study measures its meshes.
# benthic-eval's ICP with a free scale of the sparse points onto gt/mesh.ply (--init poses
# --scale free) does not converge on the low-cost rig's sparse points (60 iterations, 3 cm
# point-to-plane RMS, scale 0.84 where the camera centres say 0.90), so it is not a measure here.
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
     "lowcost rig, --scale $scale --frames $frames --scale-bars 4, $threads threads"

survey="$out/survey" noisy="$out/survey-noisy"
reuse=${REUSE:-0}
synth=(--scene tank --rig lowcost --scale "$scale" --frames "$frames" --scale-bars 4 --force)
if [[ $reuse != 1 ]]; then
  "$bin/benthic-synth" "${synth[@]}" --out "$survey" "${quiet[@]}"
  "$bin/benthic-synth" "${synth[@]}" --scale-bar-noise 0.5 --out "$noisy" "${quiet[@]}"
fi
# Bar files: the bars from FIRST to LAST of a scale_bars.yaml.
bars() {  # FILE FIRST LAST
  awk -v first="$2" -v last="$3" '/^  - id: / { id = $3 + 0 } !/^  / || id == 0 || (id >= first && id <= last)' "$1"
}
bars "$survey/scale_bars.yaml" 1 2 >"$out/bars12.yaml"
bars "$noisy/scale_bars.yaml" 1 2 >"$out/bars12-noisy.yaml"
bars "$survey/scale_bars.yaml" 1 1 >"$out/bar1.yaml"
bars "$survey/scale_bars.yaml" 3 4 >"$out/bars34.yaml"

prepare() {  # PROJECT CALIBRATION
  [[ $reuse == 1 && -f "$1/database.db" ]] && return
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

row() {  # LABEL PROJECT BARS-FILE|none [SFM-ARGS...]
  local label=$1 p=$2 file=$3; shift 3
  local with=()
  [[ $file != none ]] && with=(--scale-bars "$file")
  # The held-out bars' lengths in this model before scaling, then the model itself.
  "$bin/benthic-sfm" --project "$p" --force --threads $threads "$@" --scale-bars "$out/bars34.yaml" "${quiet[@]}"
  cp "$p/sparse/statistics.json" "$out/held-out.json"
  "$bin/benthic-sfm" --project "$p" --force --threads $threads "$@" "${with[@]}" "${quiet[@]}"
  cp -r "$p/sparse" "$out/sparse-${label// /-}"
  local cams fitted=1 held baseline
  cams=$("$bench" "$p/sparse" "$survey" | awk -F' [|] ' '{ print $1 " | " $5 " | " $6 }')
  [[ $file != none ]] && fitted=$(json "$p/sparse/statistics.json" "'%.6f' % d['scale_bars']['scale']")
  held=$(json "$out/held-out.json" "'%+.3f' % (100 * sum($fitted * b['model_length'] / b['true_m'] - 1 for b in d['scale_bars']['bars']) / len(d['scale_bars']['bars']))")
  baseline=$(json "$p/sparse/statistics.json" "'%.5f' % d['rig_baseline_m']")
  echo "| $label | $cams | $held | $baseline | $fitted |"
}

echo
echo "| run | cameras | similarity RMSE (mm) | camera-centre scale | held-out bars' scale error (%) | rig baseline in the model (m) | bars' fitted scale |"
echo "|---|---|---|---|---|---|---|"
row "given calibration, no bars" "$out/given" none
row "given calibration, bars 1-2" "$out/given" "$out/bars12.yaml"
row "given calibration, bars 1-2, 0.5 px noise" "$out/given" "$out/bars12-noisy.yaml"
row "given calibration, bar 1 only" "$out/given" "$out/bar1.yaml"
row "given calibration, --refine-rig, no bars" "$out/given" none --refine-rig
row "given calibration, --refine-rig, bars 1-2" "$out/given" "$out/bars12.yaml" --refine-rig
row "given calibration, --refine-rig, bars 1-2, 0.5 px noise" "$out/given" "$out/bars12-noisy.yaml" --refine-rig
row "true calibration, no bars" "$out/true" none
row "true calibration, bars 1-2" "$out/true" "$out/bars12.yaml"
