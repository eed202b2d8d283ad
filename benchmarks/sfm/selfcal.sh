#!/usr/bin/env bash
# benthic-sfm self-calibration and the calibration check, beside colmap mapper (issue 24).
#
#   benchmarks/sfm/selfcal.sh            (about 15 minutes on 2 cores from nothing; results in
#                                         build/benchmarks/selfcal/, the table on stdout)
#   SFM_ONLY=1 benchmarks/sfm/selfcal.sh (reuses the matched projects of an earlier run)
#   NO_BUILD=1 ...                        (runs the tools already built)
#   NO_COLMAP=1 ...                       (benthic-sfm's rows only)
#
# Two benthic-synth surveys (highend rig, --scale 0.5, seed 7: the tank with 20 frames, matched
# --pairs exhaustive, and the transect with 60, matched --pairs retrieval --retrieval-k 12: its
# lawnmower path at 20 frames leaves too little overlap for any model, benthic's or colmap's),
# mono mode on the left images alone, each made into three projects that differ only in the
# camera benthic-init is given: (a) the true calibration (gt/true_calibration.yaml's left
# camera), (b) none (benthic-init's guess: f = 1.2 x the larger side, no distortion) and (c) the
# true camera with its focal length 25 % short and no distortion (a calibration made in air,
# used under water). Each is colour-corrected, gets SIFT features (--contrast-threshold 0.02)
# and is matched (--mono). Then on each database: benthic-sfm (which
# self-calibrates (b) and checks the given calibration of (a) and (c)), on (c) also
# benthic-sfm --self-calibrate, and colmap mapper (CPU, 2 threads; it self-calibrates every
# camera: focal length and distortion). bench_sfm --mono gives the camera-centre RMSE after a
# rigid and a similarity fit to gt/poses.txt; "focal" is the model's fx against the true one;
# "check" is what benthic-sfm's calibration check said (statistics.json).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
[[ ${NO_BUILD:-0} == 1 ]] || "$root/tools/build.sh" benthic-tools bench_sfm >/dev/null
bin="$root/build/tools"
bench="$root/build/benchmarks/bench_sfm"
out="$root/build/benchmarks/selfcal"
threads=2
quiet=(--progress none --log-level warn)
mkdir -p "$out"
echo "benthic self-calibration benchmark, commit $(git -C "$root" rev-parse --short HEAD), $(nproc) cores, $threads threads"

seconds() {  # LOG COMMAND...: wall seconds (a failing command still reports its time)
  local log=$1; shift
  /usr/bin/time -f %e -o "$out/time.txt" "$@" >"$log" 2>&1 || true; tail -n 1 "$out/time.txt"
}

# The true left camera, and the same with its focal length 25 % short and no distortion.
calibrations() {  # SURVEY
  local s=$1
  python3 - "$s/gt/true_calibration.yaml" "$s/focal-25.yaml" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
def matrix(key):
    block = re.search(key + r": !!opencv-matrix.*?data: \[(.*?)\]", text, re.S).group(1)
    return [float(v) for v in block.replace("\n", " ").split(",")]
w = re.search(r"image_width: (\d+)", text).group(1)
h = re.search(r"image_height: (\d+)", text).group(1)
k = matrix("K1")
k[0] *= 0.75; k[4] *= 0.75
with open(sys.argv[2], "w") as f:
    f.write("%%YAML:1.0\n---\nimage_width: %s\nimage_height: %s\n" % (w, h))
    f.write("K: [ %s ]\nD: [ 0, 0, 0, 0 ]\n" % ", ".join(repr(v) for v in k))
PY
}

prepare() {  # PROJECT SURVEY PAIRS CALIBRATION ('' for none)
  local p=$1 s=$2 pairs=$3 cal=$4
  if [[ ${SFM_ONLY:-0} == 1 && -f "$p/database.db" ]]; then return; fi
  rm -rf "$p"
  "$bin/benthic-init" --project "$p" --images "$s/left" ${cal:+--calibration "$cal"} "${quiet[@]}"
  "$bin/benthic-colour" --project "$p" --threads $threads "${quiet[@]}"
  "$bin/benthic-features" --project "$p" --threads $threads --contrast-threshold 0.02 "${quiet[@]}"
  "$bin/benthic-match" --project "$p" --threads $threads --mono $pairs "${quiet[@]}"
}

colmap_mapper() {  # PROJECT DIR: colmap's largest model, as text, in DIR/best; prints its time
  local db="$1/database.db" dir=$2
  rm -rf "$dir" && mkdir -p "$dir"
  local image_root t best="" most=-1
  image_root=$(sqlite3 "$db" "SELECT value FROM benthic_meta WHERE key = 'image_root'")
  t=$(seconds "$out/last.log" colmap mapper --database_path "$db" --image_path "$image_root" \
      --output_path "$dir" --Mapper.num_threads $threads --Mapper.extract_colors 0)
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

focal() {  # SPARSE TRUE_F: the model's fx and its error in %
  awk -v t="$2" '!/^#/ && NF > 4 { printf "%.2f (%+.2f %%)", $5, 100 * ($5 / t - 1); exit }' "$1/cameras.txt"
}

check() {  # SPARSE: the calibration check's verdict, from statistics.json
  python3 - "$1/statistics.json" <<'PY'
import json, sys
try:
    s = json.load(open(sys.argv[1]))
except OSError:
    print(""); sys.exit()
out = []
for c in s.get("calibration_check", []):
    out.append("%s: f %.1f, the data's %.1f +- %.1f (%+.1f %%)" % (
        "WARNS" if c["warn"] else "ok" if c["conclusive"] else "inconclusive", c["focal_px"],
        c["preferred_focal_px"], c["preferred_focal_std_px"] or float("inf"),
        100 * c["focal_change"]))
for c in s.get("self_calibration", []):
    out.append("self-calibrated f %.1f %s, k1 %.4f k2 %.4f p1 %.5f p2 %.5f%s" % (c["focal_px"],
               "+- %.2f" % c["focal_std_px"] if c["covariance"] else "(covariance singular)",
               c["k1"], c["k2"], c["p1"], c["p2"],
               "" if not c["unconstrained"] else ", unconstrained: " + " ".join(c["unconstrained"])))
print("; ".join(out))
PY
}

row() {  # LABEL SPARSE SURVEY TRUE_F SECONDS
  if [[ -f "$2/images.txt" ]]; then
    echo "| $1 | $($bench "$2" "$3" --mono) | $(focal "$2" "$4") | $5 | $(check "$2") |"
  else
    echo "| $1 | no model | | | | | | | $5 | |"
  fi
}

echo
echo "| survey, camera given, run | cameras | trajectory (m) | rigid RMSE (mm) | rigid / trajectory | similarity RMSE (mm) | similarity scale | focal px (error) | wall (s) | benthic-sfm's check |"
echo "|---|---|---|---|---|---|---|---|---|---|"
declare -A frames=([tank]=20 [transect]=60)
declare -A pairs=([tank]="--pairs exhaustive" [transect]="--pairs retrieval --retrieval-k 12")
for scene in tank transect; do
  s="$out/$scene"
  [[ -d "$s" ]] || "$bin/benthic-synth" --scene $scene --rig highend --scale 0.5 \
    --frames "${frames[$scene]}" --out "$s" "${quiet[@]}"
  calibrations "$s"
  true_f=$(awk '/K1:/ { k = 1 } k && /data:/ { gsub(/[\[,]/, " "); print $2; exit }' "$s/gt/true_calibration.yaml")
  for case in true none focal-25; do
    p="$out/$scene-$case"
    case $case in
      true) prepare "$p" "$s" "${pairs[$scene]}" "$s/gt/true_calibration.yaml" ;;
      none) prepare "$p" "$s" "${pairs[$scene]}" "" ;;
      focal-25) prepare "$p" "$s" "${pairs[$scene]}" "$s/focal-25.yaml" ;;
    esac
    t=$(seconds "$p.sfm.log" "$bin/benthic-sfm" --project "$p" --force --progress none)
    row "$scene, $case, benthic-sfm" "$p/sparse" "$s" "$true_f" "$t"
    if [[ $case == focal-25 ]]; then
      t=$(seconds "$p.selfcal.log" "$bin/benthic-sfm" --project "$p" --force --self-calibrate --progress none)
      row "$scene, $case, benthic-sfm --self-calibrate" "$p/sparse" "$s" "$true_f" "$t"
    fi
    [[ ${NO_COLMAP:-0} == 1 ]] && continue
    t=$(colmap_mapper "$p" "$out/$scene-$case-colmap")
    row "$scene, $case, colmap mapper" "$out/$scene-$case-colmap/best" "$s" "$true_f" "$t"
  done
done
