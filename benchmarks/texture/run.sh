#!/usr/bin/env bash
# benthic-texture: the texture's colours against the albedo ground truth, on the true mesh and
# poses, for each water compensation, with the seam step before and after levelling, the fitted
# attenuation against the true one, and the time and peak memory of each run.
#
#   benchmarks/texture/run.sh             (about 1 h 30 on 2 cores; results in
#                                          build/benchmarks/texture/, the tables on stdout)
#   ONLY="highend-pure" benchmarks/texture/run.sh   (only these surveys)
#   FRAMES=12 SCALE=1 benchmarks/texture/run.sh     (stereo frames per survey, image scale)
#   BENTHIC_PEERS=/opt/peers benchmarks/texture/run.sh   (the peers' rows, see below)
#   BENTHIC_NO_BUILD=1 ...                (use the built binaries as they are)
#
# Each survey is benthic-synth's tank (fixed seed) with one rig (highend, lowcost) in one water
# (pure, turbid), made into a project whose sparse model holds the survey's true cameras
# (bench_texture true-model), textured on gt/mesh.ply:
#   none, original     --water none on the original images
#   none, greyworld    --water none on benthic-colour's copies (Greyworld per image, defaults)
#   model              --water model: the survey's water preset, its exposure and lights
#                      (scene.yaml: what a user of a real rig would know or measure)
#   estimate           --water estimate with the rig's lights (scene.yaml)
#   estimate, no lights --water estimate taking the lights at the camera
# and each texture is measured by benthic-eval against gt/mesh.ply's albedo (identity alignment:
# the model is in the survey's frame; --model-gamma 2.2: the texture is encoded like the
# images). The seam step is report.json's (the mean colour step across the seams, before
# levelling and after levelling and blending; the same patches).
#
# Peers: mvs-texturing's texrecon and OpenMVS's TextureMesh are not Debian packages; with
# BENTHIC_PEERS set the script says which of them it finds in $BENTHIC_PEERS/bin, but running
# them needs a converter of the project's cameras into their scene formats that is not written
# yet, so their rows are not measured.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
if [[ -z ${BENTHIC_NO_BUILD:-} ]]; then
  "$root/tools/setup.sh" >/dev/null
  "$root/tools/build.sh" benthic-tools bench_texture >/dev/null
fi
bin="$root/build/tools"
bench="$root/build/benchmarks/bench_texture"
out="$root/build/benchmarks/texture"
threads=2
frames=${FRAMES:-12}
scale=${SCALE:-1}
quiet=(--progress none --log-level warn)
mkdir -p "$out"
echo "benthic texture benchmark, commit $(git -C "$root" rev-parse --short HEAD), $(nproc) cores," \
     "$threads threads, $frames frames, scale $scale"

# Runs a command under /usr/bin/time; prints "wall_s peak_GB".
measure() {  # LOG COMMAND...
  local log=$1; shift
  /usr/bin/time -f "%e %M" -o "$out/time.txt" "$@" >"$log" 2>&1 || { echo "failed: $* (see $log)" >&2; return 1; }
  awk '{ printf "%.1f %.2f", $1, $2 / 1048576 }' "$out/time.txt"
}

# A value of the survey's scene.yaml (python3's yaml), e.g. water.attenuation_per_m.
scene() {  # SURVEY EXPRESSION (in terms of s, the parsed file)
  python3 -c "import yaml, sys; s = yaml.safe_load(open(sys.argv[1])); print($2)" "$1/scene.yaml"
}

# prepare NAME SYNTH-ARGS...: the survey and its project with the true cameras and Greyworld copies.
prepare() {
  local name=$1; shift
  local s="$out/$name" p="$out/$name-project" key="$frames $scale"
  if [[ -f "$s/made.txt" && $(cat "$s/made.txt") != "$key" ]]; then rm -rf "$s" "$p"; fi
  [[ -d "$s" ]] || { "$bin/benthic-synth" "$@" --frames "$frames" --scale "$scale" --out "$s" \
                       --threads $threads "${quiet[@]}" && echo "$key" >"$s/made.txt"; }
  if [[ ! -f "$p/sparse/images.txt" ]]; then
    rm -rf "$p"
    "$bin/benthic-init" --project "$p" --left "$s/left" --right "$s/right" \
      --calibration "$s/calibration.yaml" "${quiet[@]}"
    "$bench" true-model "$p" "$s" >/dev/null
    "$bin/benthic-colour" --project "$p" --threads $threads "${quiet[@]}"
  fi
}

# One texture run and its evaluation: a table row.
row() {  # SURVEY LABEL TEXTURE-ARGS...
  local s=$1 label=$2; shift 2
  local p="$out/$s-project" tag
  tag=$(echo "$label" | tr -cs 'a-z0-9' '-' | sed 's/-$//')
  local t
  t=$(measure "$out/$s-$tag.log" "$bin/benthic-texture" --project "$p" --mesh "$out/$s/gt/mesh.ply" \
      --threads $threads --force --log-level info --progress none "$@") || { echo "| $label | failed |"; return; }
  rm -rf "$out/$s-$tag"
  cp -r "$p/texture" "$out/$s-$tag"
  "$bin/benthic-eval" --model "$out/$s-$tag/mesh.obj" --gt "$out/$s/gt/mesh.ply" \
    --out "$out/eval-$s-$tag" --icp=false --model-gamma 2.2 --threads $threads --force "${quiet[@]}"
  python3 - "$out/eval-$s-$tag/metrics.json" "$out/$s-$tag/report.json" "$label" "$t" <<'EOF'
import json, sys
m = json.load(open(sys.argv[1])); r = json.load(open(sys.argv[2]))
wall, peak = sys.argv[4].split()
w = r["water"]
eta = ", ".join(f"{x:.3f}" for x in w["attenuation_per_m"]) if w["mode"] != "none" else "-"
veil = ", ".join(f"{x:.3f}" for x in w["veiling_light"]) if w["mode"] != "none" else "-"
print(f"| {sys.argv[3]} | {m['photometric']['mean']:.4f} | {m['photometric_angle_deg']['mean']:.2f} "
      f"| {m['photometric_angle_deg']['median']:.2f} | {eta} | {veil} "
      f"| {r['seam_step']['before_levelling']:.4f} | {r['seam_step']['after']:.4f} "
      f"| {r['textured_faces']} / {r['faces']} | {wall} | {peak} |")
EOF
}

peers() {
  local peers=${BENTHIC_PEERS:-}
  if [[ -z "$peers" ]]; then
    echo "peers: skipped (BENTHIC_PEERS is not set: texrecon and TextureMesh are not Debian packages)"
    return
  fi
  for tool in texrecon TextureMesh; do
    if [[ -x "$peers/bin/$tool" ]]; then
      echo "peers: $peers/bin/$tool found, not run: the converter of the project's cameras into its scene format is not written yet"
    else
      echo "peers: $tool not found in $peers/bin"
    fi
  done
}

run_survey() {  # NAME
  local s=$1 lights exposure preset
  lights=$(scene "$out/$s" "';'.join(','.join(str(x) for x in l['position_in_rig']) for l in s['lights'])")
  exposure=$(scene "$out/$s" "s['sensor']['exposure']")
  preset=$(scene "$out/$s" "s['water']['name']")
  local beam
  beam=$(scene "$out/$s" "s['lights'][0]['beam_exponent']")
  echo
  echo "== $s: true attenuation $(scene "$out/$s" "', '.join('%.3f' % x for x in s['water']['attenuation_per_m'])") /m," \
       "veiling light (image units) $(scene "$out/$s" "', '.join('%.3f' % (x * s['sensor']['exposure']) for x in s['water']['backscatter'])")"
  echo
  echo "| run | RGB distance | angle mean [deg] | angle median [deg] | attenuation R, G, B [/m] | veiling light R, G, B | seam step before levelling | after | textured faces | wall [s] | peak [GB] |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|"
  row "$s" "none, original" --water none --images original
  row "$s" "none, greyworld" --water none --images corrected
  row "$s" "model" --water model --water-type "$preset" --exposure "$exposure" \
    --lights "$lights" --light-beam-exponent "$beam"
  row "$s" "estimate" --water estimate --lights "$lights" --light-beam-exponent "$beam"
  row "$s" "estimate, no lights" --water estimate
}

for name in ${ONLY:-highend-pure highend-turbid lowcost-pure lowcost-turbid}; do
  rig=${name%-*}
  water=${name#*-}
  prepare "$name" --scene tank --rig "$rig" --water "$water" --seed 7
  run_survey "$name"
done
echo
peers
