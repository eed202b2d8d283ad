#!/usr/bin/env bash
# benthic-run killed with SIGKILL at a random moment of each stage, then rerun: does the run
# complete, and are its products those of an uninterrupted run?
#
#   benchmarks/run/kill.sh            (about 30 minutes on 2 cores; results in
#                                      build/benchmarks/run/, the table on stdout)
#   STAGES="mvs mesh" benchmarks/run/kill.sh      (only these stages)
#   SEED=7 benchmarks/run/kill.sh                 (another draw of the kill moments)
#   BENTHIC_NO_BUILD=1 ...                        (use the built binaries as they are)
#
# The survey: benthic-synth's tank, high-end rig, 8 stereo pairs at quarter size. The reference
# is one uninterrupted benthic-run of the whole pipeline (configs/pipelines/stereo.yaml). For
# each stage S: a copy of the reference project reruns S and everything after it (--from S
# --force); once S has run for a random share (10 % to 90 %) of its reference time, both
# benthic-run and the stage's own process get SIGKILL at once (nothing of either can clean up);
# then benthic-run is started again without --force and must finish, resuming S. Each product is
# compared with the reference's, byte for byte: the colour-corrected images, the database's
# keypoints, descriptors, matches and two-view geometries (sqlite3 dumps, in id order), the
# sparse model's text files, the fused cloud, the mesh, the textured OBJ, its material and
# textures.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
if [[ -z ${BENTHIC_NO_BUILD:-} ]]; then
  "$root/tools/setup.sh" >/dev/null
  "$root/tools/build.sh" benthic-tools >/dev/null
fi
bin="$root/build/tools"
out="$root/build/benchmarks/run"
config="$root/configs/pipelines/stereo.yaml"
stages=${STAGES:-colour features match sfm mvs mesh texture}
seed=${SEED:-1}
export OMP_WAIT_POLICY=passive  # Open3D's Poisson (docs/mesh.md)
quiet=(--progress none --log-level warn)
mkdir -p "$out"
echo "benthic-run kill benchmark, commit $(git -C "$root" rev-parse --short HEAD), $(nproc) cores, seed $seed"

survey="$out/survey"
[[ -d "$survey" ]] || "$bin/benthic-synth" --scene tank --rig highend --scale 0.25 --frames 8 \
                        --out "$survey" "${quiet[@]}"
inputs=(--left "$survey/left" --right "$survey/right" --calibration "$survey/calibration.yaml"
        --config "$config")

reference="$out/reference"
rm -rf "$reference"
"$bin/benthic-run" --project "$reference" "${inputs[@]}" "${quiet[@]}"

# The reference run's seconds for a stage (logs/run.json).
seconds_of() {  # PROJECT STAGE
  python3 -c "import json, sys; print(next(s['seconds'] for s in json.load(open(sys.argv[1]))['stages'] if s['stage'] == sys.argv[2]))" \
    "$1/logs/run.json" "$2"
}

# Every product of the pipeline as files in DIR (the database's tables dumped in id order). What
# names the run that wrote a file is left out: PLY header comments, OBJ/MTL comment lines, and
# the times in sparse/statistics.json.
products() {  # PROJECT DIR
  local p=$1 d=$2
  rm -rf "$d"; mkdir -p "$d"
  for table in keypoints descriptors matches two_view_geometries; do
    sqlite3 "$p/database.db" ".mode quote" "SELECT * FROM $table ORDER BY 1;" >"$d/db-$table.txt"
  done
  python3 - "$p" "$d" <<'EOF'
import json, pathlib, re, sys
p, d = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
files = [f for top in ("images/colour", "sparse") for f in (p / top).rglob("*") if f.is_file()]
files += [p / f for f in ("dense/fused.ply", "dense/fused.ply.vis", "mesh/mesh.ply",
                          "texture/mesh.obj", "texture/mesh.mtl", "texture/mesh-colours.ply")]
files += sorted((p / "texture").glob("mesh_*.png"))
for f in files:
    if not f.is_file():
        continue
    target = d / f.relative_to(p)
    target.parent.mkdir(parents=True, exist_ok=True)
    data = f.read_bytes()
    if f.suffix == ".ply":
        head, sep, body = data.partition(b"end_header\n")
        head = b"".join(l for l in head.splitlines(True) if not l.startswith(b"comment"))
        data = head + sep + body
    elif f.suffix in (".obj", ".mtl"):
        data = b"".join(l for l in data.splitlines(True) if not l.startswith(b"#"))
    elif f.name == "statistics.json":
        strip = lambda o: {k: strip(v) for k, v in o.items() if not re.search("second|time", k)} \
            if isinstance(o, dict) else o
        data = json.dumps(strip(json.loads(data)), indent=1, sort_keys=True).encode()
    target.write_bytes(data)
EOF
}
products "$reference" "$out/reference-products"

# The products that differ between two product folders, as "name name ..." (or "none").
differences() {  # DIR-A DIR-B
  local a=$1 b=$2 list=()
  while read -r f; do
    cmp -s "$a/$f" "$b/$f" 2>/dev/null || list+=("$f")
  done < <( (cd "$a" && find . -type f; cd "$b" && find . -type f) | sort -u | sed 's|^\./||')
  if ((${#list[@]} == 0)); then echo none; else echo "${list[*]}"; fi
}

# The control: the whole pipeline again, uninterrupted, on a copy (--from colour --force): the
# products that differ here are not deterministic, whatever a kill does.
control="$out/control"
rm -rf "$control"; cp -a "$reference" "$control"
"$bin/benthic-run" --project "$control" "${inputs[@]}" --from colour --force "${quiet[@]}"
products "$control" "$out/control-products"

echo
echo "Uninterrupted rerun (--from colour --force): products that differ from the reference:" \
     "$(differences "$out/reference-products" "$out/control-products")"
echo
echo "| stage | reference [s] | killed after [s] | rerun | rerun's stage outcome | products that differ from the reference |"
echo "|---|---:|---:|---|---|---|"
RANDOM=$seed
for stage in $stages; do
  p="$out/killed-$stage"
  rm -rf "$p"; cp -a "$reference" "$p"
  total=$(seconds_of "$reference" "$stage")
  share=$((10 + RANDOM % 81))
  delay=$(python3 -c "print(round($total * $share / 100, 2))")
  "$bin/benthic-run" --project "$p" "${inputs[@]}" --from "$stage" --force "${quiet[@]}" \
    >"$out/killed-$stage.log" 2>&1 &
  run_pid=$!
  # The stage's own process, once it has started.
  stage_pid=""
  for _ in $(seq 1 600); do
    stage_pid=$(pgrep -f -n -- "benthic-$stage --project $p" || true)
    [[ -n "$stage_pid" ]] && break
    sleep 0.1
  done
  sleep "$delay"
  kill -9 "$run_pid" ${stage_pid:+"$stage_pid"} 2>/dev/null || true
  wait "$run_pid" 2>/dev/null || true
  sleep 0.5  # the stages after S, if the kill came after S ended, got SIGTERM from the parent
  if "$bin/benthic-run" --project "$p" "${inputs[@]}" "${quiet[@]}" >"$out/rerun-$stage.log" 2>&1; then
    rerun=completed
  else
    rerun="FAILED (exit $?, $out/rerun-$stage.log)"
  fi
  outcome=$(python3 -c "import json, sys; print(next(s['outcome'] + ': ' + s['reason'] for s in json.load(open(sys.argv[1]))['stages'] if s['stage'] == sys.argv[2]))" \
    "$p/logs/run.json" "$stage" 2>/dev/null || echo "-")
  products "$p" "$out/killed-$stage-products"
  echo "| $stage | $total | $delay | $rerun | $outcome | $(differences "$out/reference-products" "$out/killed-$stage-products") |"
done
