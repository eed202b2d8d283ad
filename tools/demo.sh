#!/usr/bin/env bash
# Installs what is missing, builds benthic, runs the main job on the built-in synthetic survey,
# and prints where the results are.
#
# Today's main job is what exists of the pipeline: benthic-synth renders a small tank survey
# with exact ground truth, benthic-init makes a project of it, benthic-colour corrects its
# colours, benthic-features and benthic-match find and match features, and the real colmap
# mapper reconstructs a sparse model from benthic's matches (showing that COLMAP reads our
# format), which benthic-eval measures against the ground-truth mesh. benthic-sfm replaces
# colmap's mapper here when it lands.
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

echo
echo "== benthic-features: SIFT on the corrected images"
"$bin/benthic-features" --project "$project"

echo
echo "== benthic-match: stereo frames along the calibrated epipolar lines, left images across frames"
"$bin/benthic-match" --project "$project" --pairs sequential --overlap 5

db="$project/database.db"
sparse="$out/colmap-sparse"
if command -v colmap >/dev/null; then
  echo
  echo "== colmap mapper on benthic's matches (COLMAP reads our projects)"
  rm -rf "$sparse" && mkdir -p "$sparse"
  colmap mapper --database_path "$db" --image_path "$survey" --output_path "$sparse" \
    --Mapper.num_threads "$(nproc)" > "$out/colmap.log" 2>&1 \
    || { echo "colmap failed; its log: $out/colmap.log" >&2; exit 1; }
  # The largest model, when colmap made several.
  model="" best=0
  for m in "$sparse"/*/; do
    n=$(colmap model_analyzer --path "$m" 2>&1 | sed -n 's/.*Registered images: //p')
    if [[ -n "$n" && "$n" -gt "$best" ]]; then best=$n; model=${m%/}; fi
  done
  [[ -n "$model" ]] || { echo "colmap made no model; its log: $out/colmap.log" >&2; exit 1; }
  colmap model_analyzer --path "$model" 2>&1 | grep -E "Registered images|Points|Mean reprojection" || true
  colmap model_converter --input_path "$model" --output_path "$model" --output_type TXT \
    >> "$out/colmap.log" 2>&1

  echo
  echo "== benthic-eval: colmap's sparse points against the ground-truth mesh (camera poses, then ICP"
  echo "   with a free scale: COLMAP's model has no metric scale)"
  "$bin/benthic-eval" --model "$model/points3D.txt" --gt "$survey/gt/mesh.ply" \
    --out "$out/eval-colmap" --force --init poses --scale free --label "colmap mapper on benthic matches (mono)"
  cat "$out/eval-colmap/table.md"
fi

echo
echo "== what the project holds"
sqlite3 -header -column "$db" "
  SELECT (SELECT count(*) FROM frames) AS frames, (SELECT count(*) FROM images) AS images,
         (SELECT count(*) FROM cameras) AS cameras,
         (SELECT printf('%.4f m', baseline_m) FROM rigs) AS baseline,
         (SELECT count(*) FROM image_variants WHERE variant = 'colour') AS colour_corrected,
         (SELECT count(*) FROM keypoints) AS images_with_keypoints,
         (SELECT ifnull(sum(rows), 0) FROM keypoints) AS keypoints,
         (SELECT count(*) FROM two_view_geometries WHERE config = 2) AS verified_pairs,
         (SELECT ifnull(sum(rows), 0) FROM two_view_geometries WHERE config = 2) AS inlier_matches;"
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
  colmap model      $sparse/  (COLMAP's binary and text model; log $out/colmap.log)
  evaluation        $out/eval-colmap  (metrics.json, table.md, errors.ply, histogram.svg, heatmap.png)
Look inside:        sqlite3 $db '.tables'
TXT
