#!/usr/bin/env bash
# The tank study (configs/studies/tank.yaml) as a user runs it: `benthic-run study` on a fresh
# folder, its wall time and peak memory, then its table; and a second run with nothing changed.
#
#   benchmarks/study/run.sh                 (SCALE=0.5: about an hour on 2 cores)
#   SCALE=1 benchmarks/study/run.sh         (the full-size study: overnight)
#   SCALE=0.25 FRAMES=20 benchmarks/study/run.sh   (a first look)
#   BENTHIC_PEERS=/opt/peers ...            (adds OpenMVS's row when its programs are in bin/)
#   BENTHIC_NO_BUILD=1 ...                  (use the built binaries as they are)
#
# Results in build/benchmarks/study/scale-$SCALE/ (the study's folder: table.md, index.html,
# figures/, study.json); the table and the times on stdout, for RESULTS.md.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
if [[ -z ${BENTHIC_NO_BUILD:-} ]]; then
  "$root/tools/setup.sh" >/dev/null
  "$root/tools/build.sh" benthic-tools >/dev/null
fi
scale=${SCALE:-0.5}
frames=${FRAMES:-}
out="$root/build/benchmarks/study/scale-$scale${frames:+-frames-$frames}"
bin="$root/build/tools"
# Open3D's Poisson (benthic-mesh) waits on OpenMP threads that spin (docs/mesh.md).
export OMP_WAIT_POLICY=passive
rm -rf "$out"
mkdir -p "$(dirname "$out")"
args=(study "$root/configs/studies/tank.yaml" --scale "$scale" --out "$out" --progress none)
[[ -n $frames ]] && args+=(--frames "$frames")

echo "== benthic-run ${args[*]}"
start=$SECONDS
set +e
/usr/bin/time -f "%e s wall, %M KB peak" -o "$out.time" "$bin/benthic-run" "${args[@]}" \
  2> "$out.log"
code=$?
set -e
echo "exit $code after $((SECONDS - start)) s; $(cat "$out.time") (of the largest process); log $out.log"
cat "$out/table.md"

echo
echo "== each row's time (s, this first run) and outcome"
python3 - "$out/study.json" <<'PY'
import json, sys
study = json.load(open(sys.argv[1]))
for row in study["rows"]:
    print(f'| {row["name"]} | {row["outcome"]} | {row["seconds"]:.0f} | {row["reason"]} |')
PY

echo
echo "== the same again, nothing changed"
/usr/bin/time -f "second run: %e s wall" "$bin/benthic-run" "${args[@]}" 2> "$out.again.log" || true
tail -1 "$out.again.log"
grep -c " runs: " "$out.again.log" | sed 's/^/stages that ran again: /' || true
