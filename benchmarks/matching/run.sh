#!/usr/bin/env bash
# benthic-features and benthic-match: accuracy against ground truth and speed beside COLMAP.
#
#   benchmarks/matching/run.sh            (about 25 minutes on 2 cores; results in
#                                          build/benchmarks/matching/, summary on stdout)
#
# Accuracy: tank surveys of both rigs (20 frames, full size) from benthic-synth, colour-
# corrected, features, stereo matches; bench_stereo judges every stereo match against gt/depth
# (triangulated with the given and with the true calibration) and does the same for plain
# ratio-test matching verified by a RANSAC fundamental matrix. The Middlebury pairs in
# ../shared/data (when present): disparities of the stereo matches against the ground truth.
# Speed, side by side on the same images and features with the same thread count:
# benthic-features vs colmap feature_extractor, and exhaustive matching (all image pairs, and
# benthic's stereo default) vs colmap exhaustive_matcher. Scaling: sequential and retrieval
# matching on 50, 100 and 200 transect frames.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
"$root/tools/setup.sh" >/dev/null
"$root/tools/build.sh" benthic-tools bench_stereo >/dev/null
bin="$root/build/tools"
bench="$root/build/benchmarks/bench_stereo"
out="$root/build/benchmarks/matching"
threads=2
quiet=(--progress none --log-level warn)
mkdir -p "$out"
echo "benthic matching benchmark, commit $(git -C "$root" rev-parse --short HEAD), $(nproc) cores, $threads threads"

divide() { awk -v a="$1" -v b="$2" -v d="$3" 'BEGIN { printf "%.*f", d, a / b }'; }
seconds() { /usr/bin/time -f %e -o "$out/time.txt" "$@" >"$out/last.log" 2>&1; cat "$out/time.txt"; }

survey_project() {  # survey_project NAME SYNTH-ARGS...: renders, inits and colour-corrects once
  local name=$1; shift
  [[ -d "$out/$name" ]] || "$bin/benthic-synth" "$@" --out "$out/$name" "${quiet[@]}"
  rm -rf "$out/$name-project"
  "$bin/benthic-init" --project "$out/$name-project" --left "$out/$name/left" \
    --right "$out/$name/right" --calibration "$out/$name/calibration.yaml" "${quiet[@]}"
  "$bin/benthic-colour" --project "$out/$name-project" "${quiet[@]}"
}

echo; echo "## Stereo matches against ground truth"
for rig in highend lowcost; do
  survey_project "tank-$rig" --scene tank --rig "$rig" --frames 20
  p="$out/tank-$rig-project"
  "$bin/benthic-features" --project "$p" --threads $threads "${quiet[@]}"
  "$bin/benthic-match" --project "$p" --threads $threads --pairs sequential --overlap 1 "${quiet[@]}"
  "$bench" synth "$p" "$out/tank-$rig"
done

data="$root/../shared/data"
if [[ -d "$data" ]]; then
  echo; echo "## Middlebury (rectified; a pinhole rig of f = 1000 px, b = 0.1 m stands in for the calibration)"
  echo "| ground truth | stereo matches | GT scale | within 1 px | beyond 3 px |"
  echo "|---|---|---|---|---|"
  middlebury() {  # NAME LEFT-GLOB RIGHT-GLOB KEY WIDTH HEIGHT GT SCALE
    local p="$out/mb-$1" cal="$out/mb-$1.yaml" cx=$(( $5 / 2 )) cy=$(( $6 / 2 ))
    printf '%s\n' "%YAML:1.0" "---" "image_width: $5" "image_height: $6" \
      "K1: !!opencv-matrix" "   rows: 3" "   cols: 3" "   dt: d" "   data: [ 1000., 0., $cx, 0., 1000., $cy, 0., 0., 1. ]" \
      "D1: !!opencv-matrix" "   rows: 1" "   cols: 5" "   dt: d" "   data: [ 0., 0., 0., 0., 0. ]" \
      "K2: !!opencv-matrix" "   rows: 3" "   cols: 3" "   dt: d" "   data: [ 1000., 0., $cx, 0., 1000., $cy, 0., 0., 1. ]" \
      "D2: !!opencv-matrix" "   rows: 1" "   cols: 5" "   dt: d" "   data: [ 0., 0., 0., 0., 0. ]" \
      "R: !!opencv-matrix" "   rows: 3" "   cols: 3" "   dt: d" "   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]" \
      "T: !!opencv-matrix" "   rows: 3" "   cols: 1" "   dt: d" "   data: [ -0.1, 0., 0. ]" > "$cal"
    rm -rf "$p"
    "$bin/benthic-init" --project "$p" --left "$2" --right "$3" --pair-regex "$4" --calibration "$cal" "${quiet[@]}"
    "$bin/benthic-features" --project "$p" "${quiet[@]}"
    "$bin/benthic-match" --project "$p" "${quiet[@]}"
    "$bench" middlebury "$p" "$7" "$8"
  }
  middlebury cones "$data/middlebury-cones/Cones_LEFT.ti[f]" "$data/middlebury-cones/Cones_RIGHT.ti[f]" \
    '^(Cones)' 450 375 "$data/middlebury-cones/Cones_LEFT_GT.tif" 1
  middlebury aloe "$data/middlebury-aloe/aloeL.jp[g]" "$data/middlebury-aloe/aloeR.jp[g]" \
    '^(aloe)' 1282 1110 "$data/middlebury-aloe/aloeGT.png" auto
fi

echo; echo "## Speed beside COLMAP (tank highend, 20 frames = 40 images of 1360 x 1024, $threads threads)"
p="$out/tank-highend-project"
images="$p/images/colour"
rm -f "$out/colmap-features.db"
# --contrast-threshold 0.02 is COLMAP's default peak threshold in OpenCV's terms (OpenCV's
# default 0.04 is twice as strict), so both find comparable numbers of features.
t_ours=$(seconds "$bin/benthic-features" --project "$p" --threads $threads --force \
  --contrast-threshold 0.02 "${quiet[@]}")
t_colmap=$(seconds colmap feature_extractor --database_path "$out/colmap-features.db" --image_path "$images" \
  --SiftExtraction.use_gpu 0 --SiftExtraction.num_threads $threads --SiftExtraction.max_num_features 8192)
n_ours=$(sqlite3 "$p/database.db" "SELECT SUM(rows) FROM keypoints")
n_colmap=$(sqlite3 "$out/colmap-features.db" "SELECT SUM(rows) FROM keypoints")
echo "| features | benthic-features | colmap feature_extractor | colmap / benthic |"
echo "|---|---|---|---|"
echo "| time (s) | $t_ours | $t_colmap | $(divide $t_colmap $t_ours 2) |"
echo "| features found | $n_ours | $n_colmap | |"

# Matching: the same features (benthic's) for both; colmap on a copy of the database.
copy="$out/colmap-matches.db"
fresh_matches() { sqlite3 "$1" "DELETE FROM matches; DELETE FROM two_view_geometries"; }
fresh_matches "$p/database.db"
cp "$p/database.db" "$copy"
t_colmap=$(seconds colmap exhaustive_matcher --database_path "$copy" --SiftMatching.use_gpu 0 \
  --SiftMatching.num_threads $threads)
t_all=$(seconds "$bin/benthic-match" --project "$p" --threads $threads --mono --pairs exhaustive "${quiet[@]}")
v_all=$(sqlite3 "$p/database.db" "SELECT COUNT(*), SUM(rows) FROM two_view_geometries WHERE config = 2")
v_colmap=$(sqlite3 "$copy" "SELECT COUNT(*), SUM(rows) FROM two_view_geometries WHERE rows >= 15")
fresh_matches "$p/database.db"
t_stereo=$(seconds "$bin/benthic-match" --project "$p" --threads $threads --pairs exhaustive "${quiet[@]}")
v_stereo=$(sqlite3 "$p/database.db" "SELECT COUNT(*), SUM(rows) FROM two_view_geometries WHERE config = 2")
echo
echo "| exhaustive matching | pairs | time (s) | colmap / benthic | verified pairs, inlier matches |"
echo "|---|---|---|---|---|"
echo "| colmap exhaustive_matcher | 780 | $t_colmap | 1 | $v_colmap |"
echo "| benthic-match --mono (the same 780 pairs) | 780 | $t_all | $(divide $t_colmap $t_all 2) | $v_all |"
echo "| benthic-match (stereo: 20 stereo frames + 190 left pairs) | 210 | $t_stereo | $(divide $t_colmap $t_stereo 2) | $v_stereo |"

echo; echo "## Scaling: transect at 340 x 256 (--scale 0.25), left images"
echo "| frames | sequential --overlap 10: s | s per frame | retrieval --retrieval-k 10: s | s per frame |"
echo "|---|---|---|---|---|"
for n in 50 100 200; do
  survey_project "transect-$n" --scene transect --rig highend --scale 0.25 --frames $n
  p="$out/transect-$n-project"
  "$bin/benthic-features" --project "$p" --threads $threads "${quiet[@]}"
  t_seq=$(seconds "$bin/benthic-match" --project "$p" --threads $threads --pairs sequential --overlap 10 --force "${quiet[@]}")
  fresh_matches "$p/database.db"
  t_ret=$(seconds "$bin/benthic-match" --project "$p" --threads $threads --pairs retrieval --retrieval-k 10 --force "${quiet[@]}")
  echo "| $n | $t_seq | $(divide $t_seq $n 4) | $t_ret | $(divide $t_ret $n 4) |"
done
