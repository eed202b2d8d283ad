#!/usr/bin/env bash
# benthic-mvs: depth maps against the true depths, the fused cloud against the true surface, and
# the time and peak memory of each engine, with the peers beside them when they are installed.
#
#   benchmarks/mvs/run.sh                (about 40 minutes on 2 cores; results in
#                                         build/benchmarks/mvs/, the summary on stdout)
#   ONLY="tank-highend" benchmarks/mvs/run.sh   (only these surveys)
#   FRAMES=12 benchmarks/mvs/run.sh      (stereo frames per survey; 12 by default)
#   ENGINES="stereo" benchmarks/mvs/run.sh      (only these engines; default "stereo patchmatch")
#   BENTHIC_PEERS=/opt/peers benchmarks/mvs/run.sh   (also OpenMVS's InterfaceCOLMAP and
#                                         DensifyPointCloud from $BENTHIC_PEERS/bin, the user's
#                                         own build; MVE is not run: it cannot import COLMAP)
#
# For each survey (benthic-synth, full size, fixed seed): colour correction, features, stereo
# matching (sequential, overlap 5) and benthic-sfm (stereo; the low-cost rig with its given,
# deliberately wrong calibration and --refine-rig, as the issue asks). Then, per engine:
# benthic-mvs (2 threads) with its wall time, processor time and peak memory; bench_mvs depth
# compares every left depth map with gt/depth (before and after the multi-view check); and
# benthic-eval measures dense/fused.ply against gt/mesh.ply with the scale held (the model is
# metric), F-scores over the whole mesh and over the part the survey's cameras saw
# (--gt-visible). Peers, when installed, run on the same undistorted workspace (dense/images
# and dense/sparse), same threads and resolution, and are scored by the same benthic-eval
# command.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
"$root/tools/setup.sh" >/dev/null
"$root/tools/build.sh" benthic-tools bench_mvs >/dev/null
bin="$root/build/tools"
bench="$root/build/benchmarks/bench_mvs"
out="$root/build/benchmarks/mvs"
threads=2
frames=${FRAMES:-12}
engines=${ENGINES:-stereo patchmatch}
quiet=(--progress none --log-level warn)
mkdir -p "$out"
echo "benthic mvs benchmark, commit $(git -C "$root" rev-parse --short HEAD), $(nproc) cores, $threads threads, $frames frames"

# Runs a command under /usr/bin/time; prints "wall_s cpu_s peak_GB".
measure() {  # LOG COMMAND...
  local log=$1; shift
  /usr/bin/time -f "%e %U %S %M" -o "$out/time.txt" "$@" >"$log" 2>&1 || { echo "failed: $* (see $log)" >&2; return 1; }
  awk '{ printf "%.1f %.1f %.2f", $1, $2 + $3, $4 / 1048576 }' "$out/time.txt"
}

# prepare NAME SFM-ARGS -- SYNTH-ARGS...: a survey and its project through benthic-sfm.
prepare() {
  local name=$1; shift
  local sfm=()
  while [[ $1 != -- ]]; do sfm+=("$1"); shift; done; shift
  local s="$out/$name" p="$out/$name-project"
  if [[ -f "$s/frames.txt" && $(cat "$s/frames.txt") != "$frames" ]]; then rm -rf "$s" "$p"; fi
  [[ -d "$s" ]] || { "$bin/benthic-synth" "$@" --frames "$frames" --out "$s" "${quiet[@]}" && echo "$frames" >"$s/frames.txt"; }
  if [[ ! -f "$p/sparse/images.txt" ]]; then
    rm -rf "$p"
    "$bin/benthic-init" --project "$p" --left "$s/left" --right "$s/right" \
      --calibration "$s/calibration.yaml" "${quiet[@]}"
    "$bin/benthic-colour" --project "$p" --threads $threads "${quiet[@]}"
    "$bin/benthic-features" --project "$p" --threads $threads "${quiet[@]}"
    "$bin/benthic-match" --project "$p" --threads $threads --pairs sequential --overlap 5 "${quiet[@]}"
    "$bin/benthic-sfm" --project "$p" --threads $threads "${sfm[@]}" "${quiet[@]}"
  fi
}

# F-scores and errors of a cloud against the survey's true mesh, one table row.
score() {  # NAME SURVEY CLOUD LABEL
  "$bin/benthic-eval" --model "$3" --gt "$out/$2/gt/mesh.ply" --out "$out/eval-$1" --force \
    --init poses --model-poses "$out/$2-project/dense/sparse/images.txt" --gt-visible \
    --label "$4" "${quiet[@]}" --threads $threads
  tail -n 1 "$out/eval-$1/table.md"
}

peer_densify() {  # SURVEY ENGINE-LABEL: OpenMVS and MVE on benthic's undistorted workspace
  local s=$1 p="$out/$1-project" peers=${BENTHIC_PEERS:-}
  if [[ -z "$peers" ]]; then
    echo "  peers: skipped (BENTHIC_PEERS is not set: OpenMVS and MVE are not Debian packages)"
    return
  fi
  if [[ -x "$peers/bin/InterfaceCOLMAP" && -x "$peers/bin/DensifyPointCloud" ]]; then
    # A clean copy of the undistorted workspace: the images and the model only, so that OpenMVS
    # imports neither benthic's fused cloud nor its depth maps and starts from nothing of ours.
    local w="$out/$s-openmvs" clean="$out/$s-openmvs/workspace"
    rm -rf "$w"; mkdir -p "$clean/stereo"
    cp -r "$p/dense/images" "$p/dense/sparse" "$clean/"
    cp "$p/dense/stereo/fusion.cfg" "$p/dense/stereo/patch-match.cfg" "$clean/stereo/"
    "$peers/bin/InterfaceCOLMAP" -i "$clean" -o "$w/scene.mvs" -w "$w" >"$w/interface.log" 2>&1
    local t
    t=$(measure "$w/densify.log" "$peers/bin/DensifyPointCloud" "$w/scene.mvs" -w "$w" \
        --resolution-level 0 --max-threads $threads --process-priority 0) || t="failed"
    echo "  OpenMVS DensifyPointCloud: wall/cpu s, peak GB: $t"
    [[ $t != failed ]] && score "$s-openmvs" "$s" "$w/scene_dense.ply" "OpenMVS $s"
  else
    echo "  OpenMVS: skipped (no InterfaceCOLMAP and DensifyPointCloud in $peers/bin)"
  fi
  # MVE's makescene imports Bundler, NVM and Photosynther scenes, not a COLMAP model: its row
  # needs a converter that is not written yet.
  echo "  MVE: not run (makescene cannot import a COLMAP workspace; no converter yet)"
}

run_survey() {  # NAME
  local s=$1 p="$out/$1-project"
  echo
  echo "== $s"
  for engine in $engines; do
    local t
    t=$(measure "$out/$s-$engine.log" "$bin/benthic-mvs" --project "$p" --engine "$engine" \
        --threads $threads --force "${quiet[@]}")
    local maps
    maps=$(ls "$p/dense/depth/left" | wc -l)
    echo "  $engine: wall/cpu s, peak GB: $t ($maps left depth maps)"
    echo "    depth, engine output:     $("$bench" depth "$p" "$out/$s" raw)"
    echo "    depth, after the check:   $("$bench" depth "$p" "$out/$s" filtered)"
    echo "    fused cloud: $(score "$s-$engine" "$s" "$p/dense/fused.ply" "benthic $engine $s")"
  done
  peer_densify "$s"
}

for name in ${ONLY:-tank-highend tank-lowcost transect-highend}; do
  case $name in
    tank-highend) prepare "$name" -- --scene tank --rig highend --seed 7 ;;
    tank-lowcost) prepare "$name" --refine-rig -- --scene tank --rig lowcost --seed 7 ;;
    transect-highend) prepare "$name" -- --scene transect --rig highend --seed 7 ;;
    *) echo "unknown survey $name" >&2; exit 2 ;;
  esac
  run_survey "$name"
done
echo
echo "table columns (fused cloud): $(head -qn 1 "$out"/eval-*/table.md | head -n 1)"
