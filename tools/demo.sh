#!/usr/bin/env bash
# Installs what is missing, builds benthic, runs the main job on the built-in synthetic survey,
# and prints where the results are.
#
# The main job is the whole pipeline in one benthic-run: benthic-synth renders a small tank
# survey with exact ground truth; benthic-run then runs benthic-init, -colour, -features, -match,
# -sfm (a metric model with the stereo rig), -mvs (dense depth maps fused into an oriented cloud),
# -mesh (screened Poisson, trimmed and cleaned) and -texture (a textured OBJ), each as its own
# process, evaluates the textured mesh against the ground-truth mesh with benthic-eval (the scale
# held: the model is metric) and writes the survey report. The real colmap program then reads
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
# Open3D's Poisson (benthic-mesh) waits on OpenMP threads that spin: on a shared machine that
# costs several times its time (docs/mesh.md).
export OMP_WAIT_POLICY=passive

echo
echo "== benthic-synth: a tank survey, high-end rig, 12 stereo pairs at half size"
"$bin/benthic-synth" --scene tank --rig highend --scale 0.5 --frames 12 --out "$survey" --force

echo
echo "== benthic-run: init, colour, features, match, sfm, mvs, mesh, texture, then eval of the"
echo "   textured mesh against the ground truth and the report (a second run skips what is up to date)"
"$bin/benthic-run" --project "$project" --force --left "$survey/left" --right "$survey/right" \
  --calibration "$survey/calibration.yaml" --config "$root/configs/pipelines/stereo.yaml" \
  --gt "$survey/gt/mesh.ply"
cat "$project/eval/table.md"

sparse="$project/sparse"
if command -v colmap >/dev/null; then
  echo
  echo "== colmap model_analyzer on benthic's model (COLMAP reads our format)"
  colmap model_analyzer --path "$sparse" 2>&1 | grep -E "Registered images|Points|Mean reprojection" || true
fi

db="$project/database.db"
echo
sqlite3 -header -column "$db" "SELECT run_id, stage, outcome, message FROM stage_runs;"
cat <<TXT

Results:
  synthetic survey  $survey
                    left/ right/ images, calibration.yaml, scene.yaml, and gt/ (true
                    calibration, poses.txt, mesh.ply, depth/, albedo/): docs/synth-format.md
  project           $project  (docs/project-format.md; the stages' logs in logs/)
  database          $db  (COLMAP 3.8 schema + benthic's rig, frames, stage_runs)
  sparse model      $sparse/  (COLMAP text model + rig.txt + statistics.json: docs/sfm.md)
  dense cloud       $project/dense/fused.ply  (COLMAP's dense workspace layout: docs/mvs.md)
  mesh              $project/mesh/mesh.ply  (binary PLY, metres, normals, colours, confidence:
                    docs/mesh.md)
  textured mesh     $project/texture/mesh.obj  (+ mesh.mtl, mesh_N.png; mesh-colours.ply:
                    docs/texture.md; MeshLab, Blender and Open3D open it)
  evaluation        $project/eval/  (metrics.json, table.md, errors.ply, histogram.svg,
                    heatmap.png: docs/eval.md)
  report            $project/report/index.html  (open it in a browser: docs/run.md)
Look inside:        sqlite3 $db '.tables'
TXT
