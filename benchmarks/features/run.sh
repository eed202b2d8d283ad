#!/usr/bin/env bash
# benthic-features' default (the contrast threshold that adapts per image) against OpenCV's fixed
# 0.04 (the default before it), on tank surveys of both rigs at three image sizes.
#
#   benchmarks/features/run.sh [FEATURE-OPTIONS...]   (about 10 minutes on 2 cores; results in
#                                                       build/benchmarks/features/)
#
# For each rig (highend, lowcost) and --scale (0.25, 0.5, 1): benthic-synth --scene tank
# --frames 8 --seed 7, benthic-init, benthic-colour, then for each feature setting (the
# default, and --contrast-threshold 0.04) benthic-features, benthic-match (defaults: stereo,
# exhaustive pairs) and benthic-sfm (defaults), and prints one row: keypoints per image (median,
# fewest), the thresholds used, stereo matches, the frames registered, and bench_sfm's camera
# centre RMSE after a rigid fit and after a similarity fit (mm) with the similarity's scale ("-"
# when sfm made no model). Extra arguments go to every benthic-features run as well. Matching
# across frames is not deterministic (FLANN 1.9 shuffles its trees from std::random_device), so
# the camera errors of two runs differ (RESULTS.md gives the spread of three).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${BUILD:-$root/build}
bin="$build/tools"
bench="$build/benchmarks/bench_sfm"
out="$build/benchmarks/features"
threads=${THREADS:-2}
frames=${FRAMES:-8}
quiet=(--progress none --threads "$threads")
mkdir -p "$out"
echo "benthic features benchmark, commit $(git -C "$root" rev-parse --short HEAD), $(nproc) cores, $threads threads, $frames frames"
echo
echo "| rig | scale | image | features | keypoints per image (median, fewest) | threshold (median; range) | stereo matches | frames registered | rigid RMSE (mm) | similarity RMSE (mm), scale | features s | sfm s |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
for rig in highend lowcost; do
  for scale in 0.25 0.5 1; do
    s="$out/tank-$rig-$scale"
    [[ -d "$s" ]] || "$bin/benthic-synth" --progress none --scene tank --rig "$rig" --scale "$scale" \
      --frames "$frames" --seed 7 --out "$s" >/dev/null 2>&1
    base="$s-project"
    if [[ ! -d "$base" ]]; then
      "$bin/benthic-init" "${quiet[@]}" --project "$base" --left "$s/left" --right "$s/right" \
        --calibration "$s/calibration.yaml" >/dev/null 2>&1
      "$bin/benthic-colour" "${quiet[@]}" --project "$base" >/dev/null 2>&1
    fi
    size=$(sqlite3 "$base/database.db" "SELECT width || ' x ' || height FROM cameras LIMIT 1")
    for setting in default fixed-0.04; do
      p="$s-$setting"
      rm -rf "$p"; cp -r "$base" "$p"
      extra=("$@"); [[ $setting == fixed-0.04 ]] && extra+=(--contrast-threshold 0.04)
      start=$(date +%s.%N)
      "$bin/benthic-features" "${quiet[@]}" --project "$p" "${extra[@]}" >"$p.features.log" 2>&1
      t_features=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
      counts=$(sqlite3 "$p/database.db" "SELECT rows FROM keypoints ORDER BY rows" | awk '{ v[NR] = $1 } END { printf "%d, %d", v[int((NR + 1) / 2)], v[1] }')
      threshold=$(sed -n 's/.*contrast threshold \([^ ]*\) (median; \([^)]*\)).*/\1; \2/p' "$p.features.log")
      "$bin/benthic-match" "${quiet[@]}" --project "$p" >"$p.match.log" 2>&1 || true
      stereo=$(sed -n 's/.*stereo frames, \([0-9]*\) matches.*/\1/p' "$p.match.log")
      start=$(date +%s.%N)
      if "$bin/benthic-sfm" "${quiet[@]}" --project "$p" >"$p.sfm.log" 2>&1; then
        registered=$(sed -n 's/.*(\([0-9]* frames of [0-9]*\)) registered.*/\1/p' "$p.sfm.log")
        rmse=$("$bench" "$p/sparse" "$s" | awk -F'|' '{ gsub(/ /, ""); print $3 " | " $5 ", " $6 }')
      else
        registered="none: $(grep 'error' "$p.sfm.log" | tail -1 | sed 's/.*database.db: //' | cut -c1-70)"
        rmse="- | -"
      fi
      t_sfm=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
      echo "| $rig | $scale | $size | $setting | $counts | ${threshold:--} | ${stereo:--} | $registered | $rmse | $t_features | $t_sfm |"
    done
  done
done
