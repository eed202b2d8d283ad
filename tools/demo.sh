#!/usr/bin/env bash
# Installs what is missing, builds benthic, runs the stages that exist on the built-in example,
# and prints where the results are.
#
# The synthetic survey generator (benthic-synth) has not landed yet, so the example is the real
# stereo chessboard set in ../shared/data/stereo-calib-opencv when it is there; without it the
# demo says what it will run once the generator exists.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/tools/setup.sh"
"$root/tools/build.sh" benthic-tools

bin="$root/build/tools"
out="$root/demo-output"
data="$root/../shared/data/stereo-calib-opencv"
mkdir -p "$out"

if [[ ! -d "$data" ]]; then
  cat <<TXT

benthic demo: the example data is not here.
  The built-in synthetic survey (benthic-synth) is still to come; once it lands this demo will
  render a small tank survey with exact ground truth and run every stage on it:
    benthic-synth -> benthic-init -> benthic-colour -> benthic-features -> benthic-match
    -> benthic-sfm -> benthic-eval
  Today it runs benthic-init on the real stereo chessboard images in
    ../shared/data/stereo-calib-opencv
  which this checkout does not have. The build is in $root/build; try
    $bin/benthic-init --help
TXT
  exit 0
fi

project="$out/stereo-calib"
calibration="$out/stereo-calib-extrinsics.yml"
# OpenCV's sample keeps the intrinsics (M1 D1 M2 D2) in intrinsics.yml, which benthic-init reads
# as it is. The extrinsics below are placeholders of the right size for this rig (about 83 mm
# between the cameras), not a calibration: enough to make a project, not to measure with.
cat > "$calibration" <<'YAML'
%YAML:1.0
---
# The rest of the stereo calibration for ../shared/data/stereo-calib-opencv: the image size and
# a placeholder right_from_left (R, T). T in millimetres: pass --translation-unit mm.
image_width: 640
image_height: 480
R: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]
T: [ -83.3, 1.0, -0.3 ]
YAML

echo
echo "== benthic-init: a stereo project from the 13 chessboard pairs"
"$bin/benthic-init" --project "$project" --force \
  --left "$data/left*.jpg" --right "$data/right*.jpg" \
  --calibration "$data/intrinsics.yml" --calibration "$calibration" \
  --translation-unit mm --verify full

db="$project/database.db"
root_dir=$(sqlite3 "$db" "SELECT value FROM benthic_meta WHERE key = 'image_root'")
if command -v colmap >/dev/null; then
  echo
  echo "== colmap feature_extractor on benthic's database (COLMAP reads and extends our projects)"
  sqlite3 "$db" "SELECT name FROM images ORDER BY image_id" > "$out/image-list.txt"
  colmap feature_extractor --database_path "$db" --image_path "$root_dir" \
    --image_list_path "$out/image-list.txt" \
    --SiftExtraction.use_gpu 0 --SiftExtraction.num_threads "$(nproc)" > "$out/colmap.log" 2>&1 \
    || { echo "colmap failed; its log: $out/colmap.log" >&2; exit 1; }
fi

echo
echo "== what the project holds"
sqlite3 -header -column "$db" "
  SELECT (SELECT count(*) FROM frames) AS frames, (SELECT count(*) FROM images) AS images,
         (SELECT count(*) FROM cameras) AS cameras,
         (SELECT printf('%.4f m', baseline_m) FROM rigs) AS baseline,
         (SELECT count(*) FROM keypoints) AS images_with_keypoints,
         (SELECT ifnull(sum(rows), 0) FROM keypoints) AS keypoints;"
echo
sqlite3 -header -column "$db" "SELECT run_id, stage, outcome, message, started_at FROM stage_runs;"
cat <<TXT

Results:
  project        $project
  database       $db  (COLMAP 3.8 schema + benthic's rig, frames, stage_runs)
  image root     $root_dir  (originals are referenced, never copied)
  colmap log     $out/colmap.log
Look inside:     sqlite3 $db '.tables'
TXT
