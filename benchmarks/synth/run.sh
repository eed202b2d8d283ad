#!/usr/bin/env bash
# benthic-synth render speed and a look at the images.
#
#   benchmarks/synth/run.sh            # full-size tank surveys, both rigs (about 10 minutes)
#   benchmarks/synth/run.sh --quick    # the small survey only
#
# Prints, for each run: wall time, peak memory and rays per second; writes a contact sheet
# (left images across the survey, their albedo ground truth, and the three water types) to
# build/benchmarks/synth/contact-sheet.jpg. Results are recorded by hand in RESULTS.md, and the
# sheet is copied to benchmarks/synth/contact-sheet.jpg.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
"$root/tools/setup.sh" >/dev/null
"$root/tools/build.sh" benthic-tools >/dev/null
synth="$root/build/tools/benthic-synth"
out="$root/build/benchmarks/synth"
mkdir -p "$out"

run() {  # name, then benthic-synth arguments
  local name=$1; shift
  /usr/bin/time -f "%e %M" -o "$out/$name.time" \
    "$synth" --out "$out/$name" --force --progress none "$@" 2> "$out/$name.log"
  read -r seconds kb < "$out/$name.time"
  rays=$(grep -o '[0-9.]* M rays/s' "$out/$name.log" || echo "?")
  printf '%-28s %8.1f s  %6d MiB  %s  (%s)\n' "$name" "$seconds" $((kb / 1024)) "$rays" "$*"
}

echo "benthic-synth on $(nproc) cores, commit $(git -C "$root" rev-parse --short HEAD)"
run tank-highend-small --scene tank --rig highend --scale 0.25 --frames 8
[[ "${1:-}" == "--quick" ]] && exit 0
run tank-highend --scene tank --rig highend
run tank-lowcost --scene tank --rig lowcost
run transect-highend-short --scene transect --rig highend --frames 6
for water in coastal turbid; do
  run "tank-highend-$water" --scene tank --rig highend --frames 3 --water "$water"
done

# Contact sheet, 5 x 3 tiles: row 1, high-end survey frames 0, 20, 40, 60, 79 (left images);
# row 2, the same frames of the low-cost survey; row 3, the albedo ground truth of high-end
# frame 40, the middle of the survey in coastal and in turbid water, and a transect frame.
tiles=()
for f in 0000 0020 0040 0060 0079; do tiles+=("$out/tank-highend/left/$f.png"); done
for f in 0000 0020 0040 0060 0079; do tiles+=("$out/tank-lowcost/left/$f.jpg"); done
tiles+=("$out/tank-highend/gt/albedo/0040.png" "$out/tank-highend-coastal/left/0001.png"
        "$out/tank-highend-turbid/left/0001.png" "$out/transect-highend-short/left/0002.png")
args=()
for t in "${tiles[@]}"; do args+=("$t" --resize 272x205); done
oiiotool "${args[@]}" --mosaic:pad=4 5x3 -o "$out/contact-sheet.jpg"
echo "contact sheet: $out/contact-sheet.jpg"
