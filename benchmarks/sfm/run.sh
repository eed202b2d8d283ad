#!/usr/bin/env bash
# benthic-sfm: camera accuracy against ground truth, beside colmap mapper, and scaling.
#
#   benchmarks/sfm/run.sh            (about an hour on 2 cores, most of it rendering and
#                                     matching; results in build/benchmarks/sfm/, the summary
#                                     on stdout)
#   SFM_ONLY=1 benchmarks/sfm/run.sh  (reuses the matched projects of an earlier run: only the
#                                     structure-from-motion runs again)
#   REMATCH=1 benchmarks/sfm/run.sh   (reuses the features of an earlier run; matches again)
#   PART=scaling benchmarks/sfm/run.sh  (only the scaling part; PART=accuracy: only the rest)
#   ONLY="tank-lowcost tank-lowcost-truecal" benchmarks/sfm/run.sh  (only these accuracy surveys)
#
# Features: SIFT with --contrast-threshold 0.02 (COLMAP's default; benthic-features' default,
# OpenCV's 0.04, leaves the low-cost rig's end frames, over the dim tank floor, with 35 to 70
# features each, and their poses 5 to 15 mm off).
#
# For each synthetic survey (benthic-synth, fixed seed): colour correction, features, stereo
# matching (stereo frames, and both images of each frame across frames: --all-images, so that
# stereo and mono see the same images) and, for mono, matching every image as its own camera. The low-cost rig's calibration.yaml is off by calibration-sized errors (as a
# real one is); its survey is also run with the true calibration (gt/true_calibration.yaml), to
# tell the calibration's error from the reconstruction's. Then, on the same stereo database and matches: benthic-sfm (stereo) and colmap
# mapper (CPU, same thread count); benthic-sfm --mode mono on the mono database. bench_sfm
# compares each model's camera centres with gt/poses.txt after a rigid fit (scale 1) and after a
# similarity fit. For the transect, bench_stereo bias gives the systematic part of the matches'
# error against the true depth and poses, and bench_stereo ideal, the same databases with ideal
# keypoints, the mappers' own error (ONLY=transect-highend-ideal, after a transect run).
# Scaling: benthic-sfm's wall time per frame on 100 and 500 frames of one transect survey (the
# first 100 of its 500 frames, and all of them), with the time per frame in local and in global
# bundle adjustments.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
"$root/tools/setup.sh" >/dev/null
"$root/tools/build.sh" benthic-tools bench_sfm bench_stereo >/dev/null
bin="$root/build/tools"
bench="$root/build/benchmarks/bench_sfm"
out="$root/build/benchmarks/sfm"
threads=2
quiet=(--progress none --log-level warn)
mkdir -p "$out"
echo "benthic sfm benchmark, commit $(git -C "$root" rev-parse --short HEAD), $(nproc) cores, $threads threads"

# Wall seconds of a command (its output in LOG, or in last.log); a failing command still reports
# its time.
seconds_to() {  # LOG COMMAND...
  local log=$1; shift
  /usr/bin/time -f %e -o "$out/time.txt" "$@" >"$log" 2>&1 || true; tail -n 1 "$out/time.txt"
}
seconds() { seconds_to "$out/last.log" "$@"; }
divide() { awk -v a="$1" -v b="$2" -v d="$3" 'BEGIN { printf "%.*f", d, a / b }'; }

# prepare NAME SURVEY CALIBRATION MONO PAIRS-ARGS -- SYNTH-ARGS...: renders SURVEY once; a stereo
# project NAME-stereo with matches and, when MONO is 1, a mono one, NAME-mono.
prepare() {
  local name=$1 survey=$2 calibration=$3 mono=$4; shift 4
  local pairs=()
  while [[ $1 != -- ]]; do pairs+=("$1"); shift; done; shift
  local p="$out/$name-stereo" m="$out/$name-mono"
  if [[ ${SFM_ONLY:-0} == 1 && -f "$p/database.db" ]]; then return; fi
  if [[ ${REMATCH:-0} == 1 && -f "$p/database.db" ]]; then
    sqlite3 "$p/database.db" "DELETE FROM matches; DELETE FROM two_view_geometries;"
    "$bin/benthic-match" --project "$p" --threads $threads --all-images "${pairs[@]}" "${quiet[@]}"
    if [[ $mono == 1 && ! -f "$m/database.db" ]]; then
      echo "REMATCH=1 needs the mono project of an earlier run: $m" >&2; exit 2
    fi
    return
  fi
  [[ -d "$out/$survey" ]] || "$bin/benthic-synth" "$@" --out "$out/$survey" "${quiet[@]}"
  rm -rf "$p" "$m"
  "$bin/benthic-init" --project "$p" --left "$out/$survey/left" --right "$out/$survey/right" \
    --calibration "$out/$survey/$calibration" "${quiet[@]}"
  "$bin/benthic-colour" --project "$p" --threads $threads "${quiet[@]}"
  "$bin/benthic-features" --project "$p" --threads $threads --contrast-threshold 0.02 "${quiet[@]}"
  [[ $mono == 1 ]] && cp -r "$p" "$m"
  "$bin/benthic-match" --project "$p" --threads $threads --all-images "${pairs[@]}" "${quiet[@]}"
  if [[ $mono == 1 ]]; then
    "$bin/benthic-match" --project "$m" --threads $threads --mono "${pairs[@]}" "${quiet[@]}"
  fi
}

# colmap's largest model, as text, in DIR/best; prints its wall time.
colmap_mapper() {  # PROJECT DIR
  local db="$1/database.db" dir=$2
  rm -rf "$dir" && mkdir -p "$dir"
  local image_root
  image_root=$(sqlite3 "$db" "SELECT value FROM benthic_meta WHERE key = 'image_root'")
  local t
  t=$(seconds colmap mapper --database_path "$db" --image_path "$image_root" --output_path "$dir" \
      --Mapper.num_threads $threads --Mapper.extract_colors 0)
  local best="" most=-1
  for model in "$dir"/*/; do
    [[ -d "$model" ]] || continue
    local n
    n=$(colmap model_analyzer --path "$model" 2>&1 | sed -n 's/.*Registered images: \([0-9]*\).*/\1/p')
    if (( n > most )); then most=$n; best=$model; fi
  done
  if [[ -n "$best" ]]; then
    colmap model_converter --input_path "$best" --output_path "$best" --output_type TXT >/dev/null 2>&1
    ln -sfn "$best" "$dir/best"
  fi
  echo "$t"
}

row() {  # LABEL SPARSE SURVEY SECONDS
  if [[ -f "$2/images.txt" ]]; then
    echo "| $1 | $($bench "$2" "$3") | $4 |"
  else
    echo "| $1 | no model | | | | | | $4 |"
  fi
}

if [[ ${PART:-all} != scaling ]]; then
echo
echo "## Camera centres against ground truth"
echo
echo "| survey, run | cameras | trajectory (m) | rigid RMSE (mm) | rigid / trajectory | similarity RMSE (mm) | similarity scale | wall (s) |"
echo "|---|---|---|---|---|---|---|---|"
scene() {  # NAME SURVEY
  local name=$1 survey="$out/$2"
  local p="$out/$name-stereo" m="$out/$name-mono"
  local t_stereo t_mono t_colmap
  t_stereo=$(seconds "$bin/benthic-sfm" --project "$p" --force "${quiet[@]}")
  t_mono=$(seconds "$bin/benthic-sfm" --project "$m" --mode mono --force "${quiet[@]}")
  t_colmap=$(colmap_mapper "$p" "$out/$name-colmap")
  row "$name, benthic-sfm stereo" "$p/sparse" "$survey" "$t_stereo"
  row "$name, benthic-sfm mono" "$m/sparse" "$survey" "$t_mono"
  row "$name, colmap mapper (stereo database)" "$out/$name-colmap/best" "$survey" "$t_colmap"
  echo "| $name: colmap / benthic stereo wall time | | | | | | | $(divide "$t_colmap" "$t_stereo" 2) |"
}

wanted() { [[ -z ${ONLY:-} || " $ONLY " == *" $1 "* ]]; }
if wanted tank-highend; then
prepare tank-highend tank-highend calibration.yaml 1 --pairs sequential --overlap 10 -- \
  --scene tank --rig highend --frames 80
scene tank-highend tank-highend
fi
if wanted tank-lowcost; then
prepare tank-lowcost tank-lowcost calibration.yaml 1 --pairs sequential --overlap 10 -- \
  --scene tank --rig lowcost --frames 80
scene tank-lowcost tank-lowcost
t=$(seconds "$bin/benthic-sfm" --project "$out/tank-lowcost-stereo" --force --refine-rig "${quiet[@]}")
row "tank-lowcost, benthic-sfm stereo --refine-rig" "$out/tank-lowcost-stereo/sparse" "$out/tank-lowcost" "$t"
fi
if wanted tank-lowcost-truecal; then
prepare tank-lowcost-truecal tank-lowcost gt/true_calibration.yaml 1 --pairs sequential \
  --overlap 10 -- --scene tank --rig lowcost --frames 80
scene tank-lowcost-truecal tank-lowcost
fi
if wanted transect-highend; then
prepare transect-highend transect-highend calibration.yaml 1 --pairs retrieval --retrieval-k 12 -- \
  --scene transect --rig highend --scale 0.5 --frames 100
scene transect-highend transect-highend
echo
echo "transect-highend: the verified matches against the ground truth (bench_stereo bias)"
echo
"$root/build/benchmarks/bench_stereo" bias "$out/transect-highend-stereo" "$out/transect-highend" 4
fi
if wanted transect-highend-ideal; then
# The mapper's own error: copies of the transect's two databases whose keypoints are moved onto
# the true projections of their tracks' points, plus 0.1 px of noise (the same noise on the same
# keypoint in both), the matches unchanged (bench_stereo ideal).
echo
echo "transect-highend with ideal keypoints (bench_stereo ideal, 0.1 px of noise)"
echo
echo "| survey, run | cameras | trajectory (m) | rigid RMSE (mm) | rigid / trajectory | similarity RMSE (mm) | similarity scale | wall (s) |"
echo "|---|---|---|---|---|---|---|---|"
for mode in stereo mono; do
  if [[ ! -f "$out/transect-highend-$mode/database.db" ]]; then
    echo "transect-highend-ideal needs the matched transect of an earlier run: $out/transect-highend-$mode" >&2
    exit 2
  fi
  ideal="$out/transect-highend-ideal-$mode"
  rm -rf "$ideal" && mkdir -p "$ideal"
  cp "$out/transect-highend-$mode/database.db" "$ideal/"
  ln -s "$out/transect-highend-$mode/images" "$ideal/images"
  "$root/build/benchmarks/bench_stereo" ideal "$ideal" "$out/transect-highend" 0.1 >&2
  t=$(seconds "$bin/benthic-sfm" --project "$ideal" --mode $mode --force "${quiet[@]}")
  row "transect-highend ideal keypoints, benthic-sfm $mode" "$ideal/sparse" "$out/transect-highend" "$t"
done
fi
fi
[[ ${PART:-all} == accuracy ]] && exit 0

echo
echo "## Scaling: benthic-sfm stereo on the first 100 and all 500 frames of a transect at 340 x 256 (--scale 0.25), retrieval --retrieval-k 10"
echo
echo "| frames | registered images | wall (s), three runs | s per frame (the fastest run) | local adjustments (s per frame, that run) | global adjustments (s per frame) |"
echo "|---|---|---|---|---|---|"
# benthic-synth's transect has a fixed length, so --frames sets the frame spacing: 100 frames of
# their own would be five times sparser than 500, with five times shorter tracks. The 100-frame
# run takes the first 100 frames of the 500-frame survey instead: the same spacing and image
# content, a fifth of the path.
prepare transect-500 transect-500 calibration.yaml 0 --pairs retrieval --retrieval-k 10 -- \
  --scene transect --rig highend --scale 0.25 --frames 500
first="$out/transect-500-first100"
if [[ ! -d "$first" ]]; then
  mkdir -p "$first/left" "$first/right"
  for side in left right; do
    find "$out/transect-500/$side" -maxdepth 1 -type f | sort | head -n 100 |
      while read -r image; do ln -s "$image" "$first/$side/"; done
  done
  ln -s "$out/transect-500/calibration.yaml" "$first/calibration.yaml"
fi
prepare transect-first100 transect-500-first100 calibration.yaml 0 --pairs retrieval \
  --retrieval-k 10 --
# The machine's speed drifts from one minute to the next, so each size runs three times, the two
# sizes alternating, and the fastest run of each counts.
declare -A project=([100]=transect-first100 [500]=transect-500) wall per_frame
# The step times (seconds in local and in global adjustments, summed over the models, and the
# iterations of a local adjustment, averaged over the models by their frames) come from the debug
# log of the fastest run.
steps() {  # LOG
  sed -n 's/.*a model of \([0-9]*\) frames:.*local adjustments \([0-9.]*\) s (\([0-9.]*\) iterations each), global adjustments \([0-9.]*\) s.*/\1 \2 \3 \4/p' "$1" |
    awk '{ f += $1; l += $2; i += $1 * $3; g += $4 } END { printf "%.1f %.2f %.1f", l, i / f, g }'
}
rounds=(1 2 3)
for round in "${rounds[@]}"; do
  for n in 100 500; do
    wall[$n,$round]=$(seconds_to "$out/scaling-$n-$round.log" "$bin/benthic-sfm" \
      --project "$out/${project[$n]}-stereo" --force --progress none --log-level debug)
  done
done
for n in 100 500; do
  name=${project[$n]}
  images=$(sed -n 's/.*"images": \([0-9]*\).*/\1/p' "$out/$name-stereo/sparse/statistics.json")
  fastest=1 walls=${wall[$n,1]}
  for round in "${rounds[@]:1}"; do
    walls+=", ${wall[$n,$round]}"
    if awk -v a="${wall[$n,$round]}" -v b="${wall[$n,$fastest]}" 'BEGIN { exit !(a < b) }'; then
      fastest=$round
    fi
  done
  per_frame[$n]=$(divide "${wall[$n,$fastest]}" "$n" 4)
  read -r local_s local_iterations global_s <<<"$(steps "$out/scaling-$n-$fastest.log")"
  echo "| $n | $images of $((2 * n)) | $walls | ${per_frame[$n]} | $(divide "$local_s" "$n" 4) ($local_iterations iterations each) | $(divide "$global_s" "$n" 4) |"
done
echo
echo "Time per frame at 500 frames / at 100: $(divide "${per_frame[500]}" "${per_frame[100]}" 2)"
