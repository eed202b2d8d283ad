#!/usr/bin/env bash
# benthic-colour quality and speed.
#
#   benchmarks/colour/run.sh
#
# Quality: tank surveys of both rigs from benthic-synth, colour-corrected with the defaults;
# the mean angular colour error (linear RGB, degrees) against gt/albedo of the raw images, the
# Greyworld-corrected ones, and the range-based inverse given the true depth.
# Real data: the underwater stills in ../shared/data (when present), corrected, with a
# before/after contact sheet in build/benchmarks/colour/stills-before-after.jpg.
# Speed: images per second of OpenImageIO decode + encode (the floor) and the correction's
# own cost on top of it, one thread.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
"$root/tools/setup.sh" >/dev/null
"$root/tools/build.sh" benthic-tools bench_colour >/dev/null
bin="$root/build/tools"
bench="$root/build/benchmarks/bench_colour"
out="$root/build/benchmarks/colour"
mkdir -p "$out"
echo "benthic-colour benchmark, commit $(git -C "$root" rev-parse --short HEAD)"

for rig in highend lowcost; do
  survey="$out/tank-$rig"
  project="$out/tank-$rig-project"
  "$bin/benthic-synth" --scene tank --rig "$rig" --frames 10 --out "$survey" --force \
    --progress none --log-level warn
  "$bin/benthic-init" --project "$project" --force --left "$survey/left" --right "$survey/right" \
    --calibration "$survey/calibration.yaml" --progress none --log-level warn
  "$bin/benthic-colour" --project "$project" --force --progress none --log-level warn
  "$bench" quality "$survey" "$project"
  "$bench" speed "$survey/left"
done

stills="$root/../shared/data/underwater-stills"
if [[ -d "$stills" ]]; then
  project="$out/stills-project"
  "$bin/benthic-init" --project "$project" --force --images "$stills" --progress none --log-level warn
  "$bin/benthic-colour" --project "$project" --force --progress none --log-level warn
  "$bench" speed "$stills"
  args=()
  for i in 1 4 7 10 13 16; do args+=("$stills/uw_$i.jpg"); done
  for i in 1 4 7 10 13 16; do args+=("$project/images/colour/uw_$i.jpg"); done
  oiiotool "${args[@]}" --mosaic:pad=4 6x2 -o "$out/stills-before-after.jpg"
  echo "before (top) / after (bottom): $out/stills-before-after.jpg"
else
  echo "../shared/data/underwater-stills is absent: real-image part skipped"
fi
