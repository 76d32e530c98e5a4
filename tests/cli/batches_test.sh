#!/usr/bin/env bash
# Hair past one storage binding, through the commands a user runs: with --max-binding-mib 1 the
# hair is split into batches of whole wisps, and render, play (physics, key frames, the hybrid) and
# export write exactly the files they write with the hair whole.
# Usage: batches_test.sh PATH/TO/hairsketch FOLDER/WITH/small_scene.json
set -u
hairsketch="$1"
fixtures="$2"
source "$(dirname "$0")/common.sh"

# Scenes of a few MiB of render points in wisps of less than 1 MiB each: the small scene's wisps
# copied with other seeds and more strands, with physics and a gust; the key-frame scene with more
# strands per wisp, pure and as the hybrid.
python3 - "$fixtures" "$work" <<'PY'
import copy, json, os, sys
fixtures, work = sys.argv[1], sys.argv[2]
def absolute_head(scene):
    if "path" in scene.get("head", {}):
        scene["head"]["path"] = os.path.join(fixtures, scene["head"]["path"])
    return scene
small = absolute_head(json.load(open(os.path.join(fixtures, "small_scene.json"))))
wisps = []
for k in range(4):
    for w in small["wisps"]:
        c = copy.deepcopy(w)
        c["strands"] = 500
        c["seed"] = 10 * k + len(wisps) + 1
        wisps.append(c)
small["wisps"] = wisps
small["physics"] = {"enabled": True}
json.dump(small, open(os.path.join(work, "physics.json"), "w"))
keys = absolute_head(json.load(open(os.path.join(fixtures, "keyframe_scene.json"))))
def more_strands(node):
    if isinstance(node, dict):
        if "strands" in node and isinstance(node["strands"], int): node["strands"] = 300
        for v in node.values(): more_strands(v)
    elif isinstance(node, list):
        for v in node: more_strands(v)
more_strands(keys)
keys["keyFrames"]["physicsWeight"] = 0.0
json.dump(keys, open(os.path.join(work, "keys.json"), "w"))
keys["keyFrames"]["physicsWeight"] = 0.5
json.dump(keys, open(os.path.join(work, "hybrid.json"), "w"))
PY

# same_output NAME WHOLE SPLIT: two files with the same bytes.
same_output() {
  if cmp -s "$2" "$3"; then pass; else fail "$1: the batched output differs from the whole"; fi
}
# batched NAME LOG: the run said it split the hair.
batched() {
  if grep -qE "batches: ([2-9]|[1-9][0-9]+)" "$2"; then pass; else fail "$1: the hair was not split"; cat "$2"; fi
}

expect_ok "render whole" "$hairsketch" render "$work/physics.json" --size 160x90 --out "$work/whole.png"
expect_ok "render batched" "$hairsketch" render "$work/physics.json" --size 160x90 --out "$work/split.png" --max-binding-mib 1
batched "render" "$work/out.txt"
same_output "render" "$work/whole.png" "$work/split.png"

for scene in physics keys hybrid; do
  expect_ok "play $scene whole" "$hairsketch" play "$work/$scene.json" --frames 4 --size 160x90 --out "$work/$scene-whole"
  expect_ok "play $scene batched" "$hairsketch" play "$work/$scene.json" --frames 4 --size 160x90 --out "$work/$scene-split" \
    --max-binding-mib 1
  batched "play $scene" "$work/out.txt"
  for f in 00000 00003; do same_output "play $scene frame $f" "$work/$scene-whole/frame-$f.png" "$work/$scene-split/frame-$f.png"; done
done

expect_ok "export whole" "$hairsketch" export "$work/physics.json" --frame 3 --out "$work/whole.hair"
expect_ok "export batched" "$hairsketch" export "$work/physics.json" --frame 3 --out "$work/split.hair" --max-binding-mib 1
batched "export" "$work/out.txt"
same_output "export" "$work/whole.hair" "$work/split.hair"

expect_error "a limit of 0" "--max-binding-mib: expected an integer in [1, 4096], got 0" \
  "$hairsketch" render "$work/physics.json" --out "$work/never.png" --max-binding-mib 0
[ ! -e "$work/never.png" ] && pass || fail "a refused limit writes no picture"

finish batches_test
