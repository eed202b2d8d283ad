#!/usr/bin/env bash
# Installs what is missing, builds benthic, runs the main job on the built-in synthetic survey,
# and prints where the results are.
#
# Today's main job is what exists of the pipeline: benthic-synth renders a small tank survey
# with exact ground truth, benthic-init makes a project of it, benthic-colour corrects its
# colours, benthic-features and benthic-match find and match features, benthic-sfm builds a
# metric sparse model with the stereo rig, benthic-mvs makes dense depth maps and fuses them into
# an oriented cloud, benthic-mesh meshes it (screened Poisson, trimmed and cleaned), and
# benthic-eval measures the sparse points, the dense cloud and the mesh against the ground-truth
# mesh with the scale held (the model is metric). The real colmap program then reads
# benthic's model (model_analyzer), showing that COLMAP reads our format.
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
sparse="$project/sparse"
echo
echo "== benthic-sfm: incremental structure from motion, one rig pose per frame (metric)"
"$bin/benthic-sfm" --project "$project" --force

echo
echo "== benthic-eval: benthic's sparse points against the ground-truth mesh (camera poses, then"
echo "   ICP with the scale held: the stereo model is metric)"
"$bin/benthic-eval" --model "$sparse/points3D.txt" --gt "$survey/gt/mesh.ply" \
  --out "$out/eval-sfm" --force --init poses --label "benthic-sfm stereo"
cat "$out/eval-sfm/table.md"

echo
echo "== benthic-mvs: a depth map per frame from its rectified pair, checked and fused (dense/)"
"$bin/benthic-mvs" --project "$project" --force

echo
echo "== benthic-eval: the dense cloud against the ground-truth mesh (F-scores also over the part"
echo "   of the surface the survey's cameras saw)"
"$bin/benthic-eval" --model "$project/dense/fused.ply" --gt "$survey/gt/mesh.ply" \
  --out "$out/eval-mvs" --force --init poses --model-poses "$project/dense/sparse/images.txt" \
  --gt-visible --label "benthic-mvs stereo"
cat "$out/eval-mvs/table.md"

echo
echo "== benthic-mesh: screened Poisson on the dense cloud, trimmed to the points and cleaned (mesh/)"
"$bin/benthic-mesh" --project "$project" --force

echo
echo "== benthic-eval: the mesh against the ground-truth mesh"
"$bin/benthic-eval" --model "$project/mesh/mesh.ply" --gt "$survey/gt/mesh.ply" \
  --out "$out/eval-mesh" --force --init poses --model-poses "$project/dense/sparse/images.txt" \
  --gt-visible --label "benthic-mesh poisson"
cat "$out/eval-mesh/table.md"

if command -v colmap >/dev/null; then
  echo
  echo "== colmap model_analyzer on benthic's model (COLMAP reads our format)"
  colmap model_analyzer --path "$sparse" 2>&1 | grep -E "Registered images|Points|Mean reprojection" || true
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
  sparse model      $sparse/  (COLMAP text model + rig.txt + statistics.json: docs/sfm.md)
  dense cloud       $project/dense/fused.ply  (COLMAP's dense workspace layout: docs/mvs.md)
  mesh              $project/mesh/mesh.ply  (binary PLY, metres, normals, colours, confidence:
                    docs/mesh.md)
  evaluation        $out/eval-sfm, $out/eval-mvs, $out/eval-mesh  (metrics.json, table.md, errors.ply,
                    histogram.svg, heatmap.png)
Look inside:        sqlite3 $db '.tables'
TXT
