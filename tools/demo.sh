#!/usr/bin/env bash
# Installs what is missing, builds benthic, runs the main job on the built-in synthetic survey,
# and prints where the results are.
#
# Today's main job is what exists of the pipeline: benthic-synth renders a small tank survey
# with exact ground truth, benthic-init makes a project of it, benthic-colour corrects its
# colours, and the real colmap program extracts features into that project's database
# (showing that COLMAP reads our format). The later stages (features, matching, sfm, eval)
# join this script as they land.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/tools/setup.sh"
"$root/tools/build.sh" benthic-tools

bin="$root/build/tools"
out="$root/demo-output"
survey="$out/tank-highend"
project="$out/tank-highend-project"
mkdir -p "$out"

echo
echo "== benthic-synth: a tank survey, high-end rig, 12 stereo pairs at half size"
"$bin/benthic-synth" --scene tank --rig highend --scale 0.5 --frames 12 --out "$survey" --force

echo
echo "== benthic-init: a stereo project from the survey"
"$bin/benthic-init" --project "$project" --force --left "$survey/left" --right "$survey/right" \
  --calibration "$survey/calibration.yaml" --verify full

echo
echo "== benthic-colour: Greyworld colour correction into the project"
"$bin/benthic-colour" --project "$project"

db="$project/database.db"
if command -v colmap >/dev/null; then
  echo
  echo "== colmap feature_extractor on benthic's database (COLMAP reads and extends our projects)"
  # Only the project's images: the survey folder also holds gt/albedo/*.png.
  sqlite3 "$db" "SELECT name FROM images ORDER BY image_id" > "$out/image-list.txt"
  colmap feature_extractor --database_path "$db" --image_path "$survey" \
    --image_list_path "$out/image-list.txt" --SiftExtraction.use_gpu 0 --SiftExtraction.num_threads "$(nproc)" > "$out/colmap.log" 2>&1 \
    || { echo "colmap failed; its log: $out/colmap.log" >&2; exit 1; }
fi

echo
echo "== what the project holds"
sqlite3 -header -column "$db" "
  SELECT (SELECT count(*) FROM frames) AS frames, (SELECT count(*) FROM images) AS images,
         (SELECT count(*) FROM cameras) AS cameras,
         (SELECT printf('%.4f m', baseline_m) FROM rigs) AS baseline,
         (SELECT count(*) FROM image_variants WHERE variant = 'colour') AS colour_corrected,
         (SELECT count(*) FROM keypoints) AS images_with_keypoints,
         (SELECT ifnull(sum(rows), 0) FROM keypoints) AS keypoints;"
echo
sqlite3 -header -column "$db" "SELECT run_id, stage, outcome, message, started_at FROM stage_runs;"
cat <<TXT

Results:
  synthetic survey  $survey
                    left/ right/ images, calibration.yaml, scene.yaml, and gt/ (true
                    calibration, poses.txt, mesh.ply, depth/, albedo/): docs/synth-format.md
  project           $project
  colour-corrected  $project/images/colour/
  database          $db  (COLMAP 3.8 schema + benthic's rig, frames, stage_runs)
  colmap log        $out/colmap.log
Look inside:        sqlite3 $db '.tables'
TXT
