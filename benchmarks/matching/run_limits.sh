#!/usr/bin/env bash
# benthic-match's stereo pixel limits on images larger than 1360 px: the former fixed limits
# (--max-scale 8 --gradient-radius 80 --photometric-radius 2 --photometric-max-offset 0.5)
# against the default that scales them with the image (docs/match.md), and larger ones.
#
#   benchmarks/matching/run_limits.sh   (about 3 minutes on 2 cores; results in
#                                        build/benchmarks/matching-limits/)
#
# 1. The high-end tank rendered at --scale 2 (2720 x 2048, 2 frames), colour-corrected, default
#    features; bench_stereo synth judges each run's stereo matches against gt/depth.
# 2. Middlebury's Aloe (../shared/data, when present): the strip x 300..939, y 400..549 of both
#    views enlarged 4 times (oiiotool, 2560 x 600: blurred per pixel as large real images are),
#    a pinhole rig of f = 4000 px and b = 0.1 m; bench_stereo middlebury judges the disparities
#    against the ground truth cut and enlarged the same way (its scale measured: auto).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${BUILD:-$root/build}
bin="$build/tools"
bench="$build/benchmarks/bench_stereo"
out="$build/benchmarks/matching-limits"
quiet=(--progress none --threads 2)
mkdir -p "$out"
former=(--max-scale 8 --gradient-radius 80 --photometric-radius 2 --photometric-max-offset 0.5)
runs=("former" "default" "radius16" "issue")
options() {
  case $1 in
    former) echo "${former[*]}" ;;
    default) echo "" ;;
    radius16) echo "--photometric-radius 16" ;;
    issue) echo "--max-scale 400 --photometric-radius 32 --gradient-radius 300" ;;
  esac
}
echo "benthic stereo limits benchmark, commit $(git -C "$root" rev-parse --short HEAD)"

echo; echo "## Tank, high-end rig, --scale 2 (2720 x 2048), 2 frames"
s="$out/tank-2"; p="$out/tank-2-project"
[[ -d "$s" ]] || "$bin/benthic-synth" --progress none --scene tank --rig highend --scale 2 \
  --frames 2 --out "$s" >/dev/null 2>&1
if [[ ! -d "$p" ]]; then
  "$bin/benthic-init" "${quiet[@]}" --project "$p" --left "$s/left" --right "$s/right" \
    --calibration "$s/calibration.yaml" >/dev/null 2>&1
  "$bin/benthic-colour" "${quiet[@]}" --project "$p" >/dev/null 2>&1
  "$bin/benthic-features" "${quiet[@]}" --project "$p" >/dev/null 2>&1
fi
for run in "${runs[@]}"; do
  # shellcheck disable=SC2046
  "$bin/benthic-match" "${quiet[@]}" --project "$p" --force $(options $run) 2>&1 | grep "stereo filters" | sed 's/.*\] //'
  echo "$run: $("$bench" synth "$p" "$s" | grep 'epipolar band')"
done

data="$root/../shared/data/middlebury-aloe"
if [[ -d "$data" ]]; then
  echo; echo "## Middlebury Aloe, a 640 x 150 strip enlarged 4 times (2560 x 600)"
  a="$out/aloe-strip"; p="$out/aloe-strip-project"
  rm -rf "$a" "$p"; mkdir -p "$a/left" "$a/right"
  oiiotool "$data/aloeL.jpg" --cut 640x150+300+400 --resize 400% -o "$a/left/0001.png"
  oiiotool "$data/aloeR.jpg" --cut 640x150+300+400 --resize 400% -o "$a/right/0001.png"
  oiiotool "$data/aloeGT.png" --cut 640x150+300+400 --resize:filter=box 400% -o "$a/gt.png"
  m() { printf '%s\n' "$1: !!opencv-matrix" "   rows: $2" "   cols: $3" "   dt: d" "   data: [ $4 ]"; }
  k="4000., 0., 1280., 0., 4000., 300., 0., 0., 1."
  { printf '%s\n' "%YAML:1.0" "---" "image_width: 2560" "image_height: 600"
    m K1 3 3 "$k"; m D1 1 5 "0., 0., 0., 0., 0."; m K2 3 3 "$k"; m D2 1 5 "0., 0., 0., 0., 0."
    m R 3 3 "1., 0., 0., 0., 1., 0., 0., 0., 1."; m T 3 1 "-0.1, 0., 0."; } > "$a/calibration.yaml"
  "$bin/benthic-init" "${quiet[@]}" --project "$p" --left "$a/left" --right "$a/right" \
    --calibration "$a/calibration.yaml" >/dev/null 2>&1
  "$bin/benthic-features" "${quiet[@]}" --project "$p" >/dev/null 2>&1
  echo "| run | ground truth | stereo matches | GT scale | within 1 px | beyond 3 px |"
  for run in "${runs[@]}"; do
    # shellcheck disable=SC2046
    "$bin/benthic-match" "${quiet[@]}" --project "$p" --force --min-depth 0.3 --max-depth 5 $(options $run) >/dev/null 2>&1
    echo "| $run $("$bench" middlebury "$p" "$a/gt.png" auto | tail -1)"
  done
fi
