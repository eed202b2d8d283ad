#!/usr/bin/env bash
# benthic-run killed with SIGKILL at a random moment of each stage, then rerun: does the run
# complete, and are its products those of an uninterrupted run?
#
#   benchmarks/run/kill.sh            (about 20 minutes on 2 cores; results in
#                                      build/benchmarks/run/, the table on stdout)
#   STAGES="mvs mesh" benchmarks/run/kill.sh      (only these stages)
#   SEED=7 benchmarks/run/kill.sh                 (another draw of the kill moments)
#   BENTHIC_NO_BUILD=1 ...                        (use the built binaries as they are)
#
# The survey: benthic-synth's tank, high-end rig, 8 stereo pairs at quarter size, in one project
# (a copy of a project is no test: every stage's inputs digest holds its files' paths, so a copy
# redoes everything). First the whole pipeline (configs/pipelines/stereo.yaml) runs
# uninterrupted, then once more from colour with --force (the control: the products that differ
# between two uninterrupted runs are not deterministic, whatever a kill does). Then, for each
# stage S in turn: S's successful runs are deleted from stage_runs (so that S has work to do
# with the same inputs and options, as on a first run) and benthic-run starts; once S has run for
# a random share (10 % to 90 %) of its uninterrupted time, benthic-run and the stage's own
# process both get SIGKILL (neither can clean up); then benthic-run again, which must finish,
# resuming S. The products after that are compared, byte for byte, with those before the kill (the last
# uninterrupted state): the colour-corrected images, the database's keypoints, descriptors,
# matches and two-view geometries (sqlite3 dumps in id order), the sparse model's text files,
# the fused cloud and its visibility file, the mesh, the textured OBJ, its material, textures
# and vertex-coloured PLY. S's own products must be identical where the control's are; the
# stages after S rerun on S's products, and may differ only where the control's differ.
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

p="$out/project"
rm -rf "$p"
"$bin/benthic-run" --project "$p" "${inputs[@]}" "${quiet[@]}"
cp "$p/logs/run.json" "$out/uninterrupted-run.json"

# The seconds a stage took in the uninterrupted run.
seconds_of() {  # STAGE
  python3 -c "import json, sys; print(round(next(s['seconds'] for s in json.load(open(sys.argv[1]))['stages'] if s['stage'] == sys.argv[2]), 2))" \
    "$out/uninterrupted-run.json" "$1"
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
products "$p" "$out/products-first"

# The products that differ between two product folders, as "name name ..." (or "none").
differences() {  # DIR-A DIR-B
  local a=$1 b=$2 list=()
  while read -r f; do
    cmp -s "$a/$f" "$b/$f" 2>/dev/null || list+=("$f")
  done < <( (cd "$a" && find . -type f; cd "$b" && find . -type f) | sort -u | sed 's|^\./||')
  if ((${#list[@]} == 0)); then echo none; else echo "${list[*]}"; fi
}

# A stage's own products, as names in a product folder (a pattern for grep -E).
own() {  # STAGE
  case $1 in
    colour) echo '^images/colour/' ;;
    features) echo '^db-(keypoints|descriptors)' ;;
    match) echo '^db-(matches|two_view_geometries)' ;;
    sfm) echo '^sparse/' ;;
    mvs) echo '^dense/' ;;
    mesh) echo '^mesh/' ;;
    texture) echo '^texture/' ;;
  esac
}

"$bin/benthic-run" --project "$p" "${inputs[@]}" --from colour --force "${quiet[@]}"
products "$p" "$out/products-control"
control=$(differences "$out/products-first" "$out/products-control")
echo
echo "Two uninterrupted runs (the second --from colour --force): products that differ: $control"
echo
echo "| stage | uninterrupted [s] | killed after [s] | rerun | the stage on the rerun | its own products | the others that differ |"
echo "|---|---:|---:|---|---|---|---|"
before="$out/products-control"
RANDOM=$seed
for stage in $stages; do
  total=$(seconds_of "$stage")
  share=$((10 + RANDOM % 81))
  delay=$(python3 -c "print(round($total * $share / 100, 2))")
  sqlite3 "$p/database.db" "DELETE FROM stage_runs WHERE stage = '$stage' AND outcome = 'success';"
  "$bin/benthic-run" --project "$p" "${inputs[@]}" "${quiet[@]}" >"$out/killed-$stage.log" 2>&1 &
  run_pid=$!
  stage_pid=""
  for _ in $(seq 1 600); do  # the stage's own process, once it has started
    stage_pid=$(pgrep -f -n -- "benthic-$stage --project $p" || true)
    [[ -n "$stage_pid" ]] && break
    sleep 0.1
  done
  sleep "$delay"
  kill -9 "$run_pid" ${stage_pid:+"$stage_pid"} 2>/dev/null || true
  wait "$run_pid" 2>/dev/null || true
  sleep 0.5  # a later stage, if S had ended, got SIGTERM as its parent died
  if "$bin/benthic-run" --project "$p" "${inputs[@]}" --progress none >"$out/rerun-$stage.log" 2>&1; then
    rerun=completed
  else
    rerun="FAILED (exit $?, $out/rerun-$stage.log)"
  fi
  # What the rerun said of S (its log, at info level: "run: S runs: ..." or "resumes: ...").
  outcome=$(grep -oE "run: $stage (runs|resumes|skipped)[^\"]*" "$out/rerun-$stage.log" | head -1 || true)
  products "$p" "$out/products-$stage"
  diff_list=$(differences "$before" "$out/products-$stage" | tr ' ' '\n' | grep -v '^none$' || true)
  mine=$(grep -E "$(own "$stage")" <<<"$diff_list" | tr '\n' ' ' || true)
  others=$(grep -vE "$(own "$stage")" <<<"$diff_list" | tr '\n' ' ' || true)
  echo "| $stage | $total | $delay | $rerun | $outcome | ${mine:-identical} | ${others:-none} |"
  before="$out/products-$stage"
done
