#!/usr/bin/env bash
# End-to-end checks of the hairsketch program: every subcommand on real files, and bad input that
# must fail with a message naming what is wrong, without touching existing output.
# Usage: cli_test.sh PATH/TO/hairsketch FOLDER/WITH/small_scene.json PATH/TO/hs_kill_at_fsync.so
set -u
hairsketch="$1"
fixtures="$2"
kill_at_fsync="$3"
source "$(dirname "$0")/common.sh"

scene="$fixtures/small_scene.json"

expect_ok "help" "$hairsketch" --help
grep -q "render" "$work/out.txt" && pass || fail "help lists render"
expect_ok "render --help" "$hairsketch" render --help

expect_ok "demo" "$hairsketch" demo --out "$work/demo" --scene-out "$work/demo/demo.json" --size 320x180 --frames 2 --key-frames 2
for view in front left back right; do
  [ -s "$work/demo/demo-$view.png" ] && pass || fail "demo wrote demo-$view.png"
done
grep -q "^GPU time: [0-9.]* ms a frame" "$work/out.txt" && pass || fail "demo prints the frame's GPU time"
grep -q "strand formation" "$work/out.txt" && fail "demo times each pass without --pass-times" || pass
[ -s "$work/demo/animation/frame-00001.png" ] && pass || fail "demo wrote its animation"
[ -s "$work/demo/keyframes/frame-00001.png" ] && pass || fail "demo wrote its key-frame animation"
grep -q "key frames: 4 keys" "$work/out.txt" && pass || fail "demo plays four key frames"
[ -s "$work/demo/demo-keyframes.json" ] && pass || fail "demo wrote its key-frame scene"

# Key frames: a timeline of three keys (an edit that grows a wisp and adds one, then a new style).
keys="$fixtures/keyframe_scene.json"
expect_ok "info key frames" "$hairsketch" info "$keys"
grep -q "^key frames: 3 keys over 12 frames" "$work/out.txt" && pass || fail "info prints the timeline"
grep -q "key 2 at frame 11: 2 wisps" "$work/out.txt" && pass || fail "info prints each key"
expect_ok "info key frames --json" "$hairsketch" info "$keys" --json
grep -q '"keyFrameTimeline"' "$work/out.txt" && pass || fail "info --json has the timeline"
expect_ok "play key frames" "$hairsketch" play "$keys" --out "$work/keys" --size 160x90
[ -s "$work/keys/frame-00011.png" ] && [ ! -e "$work/keys/frame-00012.png" ] && pass || fail "play plays the whole timeline"
grep -q "key frames" "$work/out.txt" && pass || fail "play prints the key-frame pass"
expect_ok "export key 0" "$hairsketch" export "$keys" --frame 0 --out "$work/key0.hair"
expect_ok "export in-between" "$hairsketch" export "$keys" --frame 3 --out "$work/key3.hair"
cmp -s "$work/key0.hair" "$work/key3.hair" && fail "an in-between differs from the key" || pass
sed 's/"inbetweens": 5/"inbetweens": 0/' "$keys" > "$work/keys0.json"
expect_error "zero in-betweens" "keyFrames.keys[0].inbetweens" "$hairsketch" play "$work/keys0.json" --out "$work/keys"
sed 's/"inbetweens": 5/"inbetweens": 10000000/' "$keys" > "$work/keysbig.json"
expect_error "10^7 in-betweens" "keyFrames.keys[0].inbetweens" "$hairsketch" info "$work/keysbig.json"
sed 's/"wisp": 1,/"wisp": 7,/' "$keys" > "$work/keysmissing.json"
expect_error "edit of a missing wisp" "keyFrames.keys[0] (key 1).replace[0].wisp: expected the index of a wisp of key 0 (0 to 1), got 7" "$hairsketch" export "$work/keysmissing.json" --out "$work/x.hair"
[ ! -e "$work/x.hair" ] && pass || fail "a refused scene writes nothing"

expect_ok "info" "$hairsketch" info "$work/demo/demo.json"
grep -q "^strands: " "$work/out.txt" && pass || fail "info prints strands"
expect_ok "info --json" "$hairsketch" info "$work/demo/demo.json" --json
grep -q '"strands":' "$work/out.txt" && pass || fail "info --json has strands"

expect_ok "render" "$hairsketch" render "$scene" --out "$work/small.png" --size 200x120
[ "$(head -c 4 "$work/small.png" | od -An -c | tr -d ' ')" = "211PNG" ] && pass || fail "render wrote a PNG"

expect_ok "export" "$hairsketch" export "$scene" --format hair --out "$work/small.hair"
[ "$(head -c 4 "$work/small.hair")" = "HAIR" ] && pass || fail "export wrote a cyHair file"

expect_ok "play" "$hairsketch" play "$scene" --frames 3 --out "$work/play" --size 160x90 --pass-times
[ -s "$work/play/frame-00002.png" ] && pass || fail "play wrote frame-00002.png"
grep -q "median over frames, GPU time per pass" "$work/out.txt" && pass || fail "play --pass-times prints median pass times"
grep -q "^  strand formation  *[0-9.]* ms" "$work/out.txt" && pass || fail "play --pass-times prints the strand formation pass"
grep -q "^  dynamics  *[0-9.]* ms" "$work/out.txt" && pass || fail "play --pass-times prints the dynamics pass"
expect_ok "render --pass-times" "$hairsketch" render "$scene" --out "$work/small-timed.png" --size 200x120 --pass-times
grep -q "^  render  *[0-9.]* ms" "$work/out.txt" && pass || fail "render --pass-times prints the render pass"
# A still at a level of detail: its density compensation measured first, each level's width said.
expect_ok "render --lod" "$hairsketch" --validation render "$scene" --out "$work/small-lod.png" --size 200x120 --lod 20 --pass-times
grep -q "^  strand formation  *[0-9.]* ms" "$work/out.txt" && fail "render --lod forms the hairstyle again after measuring its widths" || pass
grep -q "^  render  *[0-9.]* ms" "$work/out.txt" && pass || fail "render --lod --pass-times prints the render pass"
grep -q "^density compensation: measured, [0-9.]* px at 1.56 %" "$work/out.txt" && pass || fail "render --lod measured its widths"
grep -q "\[vulkan" "$work/out.txt" && fail "validation messages with --lod" || pass
expect_ok "export --frame" "$hairsketch" export "$scene" --format hair --frame 5 --out "$work/frame5.hair"
[ "$(head -c 4 "$work/frame5.hair")" = "HAIR" ] && pass || fail "export --frame wrote a cyHair file"
expect_error "play without frames" "--frames" "$hairsketch" play "$scene" --frames 0 --out "$work/play"

# Bad input: clear messages, non-zero exits, existing output untouched.
cp "$work/small.png" "$work/keep.png"
expect_error "missing scene" "nope.json" "$hairsketch" render "$work/nope.json" --out "$work/small.png"
sed 's/"pressure": 0.5, "tiltX"/"pressure": 2.5, "tiltX"/' "$scene" > "$work/pressure.json"
expect_error "pressure out of range" "wisps[0].stroke.samples[1].pressure" "$hairsketch" render "$work/pressure.json" --out "$work/small.png"
sed 's/"strands": 120/"strands": 0/' "$scene" > "$work/zero.json"
expect_error "zero strands" "wisps[0].strands" "$hairsketch" info "$work/zero.json"
sed 's/"strands": 120/"strands": 1000000000/' "$scene" > "$work/huge.json"
expect_error "10^9 strands" "wisps[0].strands" "$hairsketch" export "$work/huge.json" --out "$work/small.hair"
sed 's/{"x": 685.0, "y": 268.0,/{"x": 20.0, "y": 20.0,/' "$scene" > "$work/off.json"
expect_error "stroke off the scalp" "off the scalp" "$hairsketch" render "$work/off.json" --out "$work/small.png"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\n' > "$work/nofaces.obj"
sed 's|"head": {"kind": "builtin"|"head": {"kind": "obj", "path": "nofaces.obj"|' "$scene" > "$work/obj.json"
expect_error "OBJ without faces" "no faces" "$hairsketch" render "$work/obj.json" --out "$work/small.png"
# A physics setting the solver cannot run (bendStiffness below 0.5) is refused when the scene is
# read, by file and field, before anything is written: a scene that loads, plays.
sed 's/"spiralStepDegrees": 30.0,/"spiralStepDegrees": 30.0, "physics": {"bendStiffness": 0.3},/' "$scene" > "$work/soft.json"
expect_error "info of a too soft bend" "$work/soft.json: physics.bendStiffness: expected a number in [0.5,1], got 0.3" "$hairsketch" info "$work/soft.json"
grep -q "^strands: " "$work/out.txt" && fail "a refused info printed the scene" || pass
expect_error "play of a too soft bend" "$work/soft.json: physics.bendStiffness: expected a number in [0.5,1], got 0.3" "$hairsketch" play "$work/soft.json" --frames 3 --out "$work/soft" --size 160x90
# A disk that fills while a picture is saved (a file-size limit stands in for it): the save fails
# with the file named and the picture that was there before is left as it was, with no temporary.
"$hairsketch" render "$scene" --out "$work/kept.png" --size 200x120 > /dev/null 2>&1
cp "$work/kept.png" "$work/kept-before.png"
expect_error "a save to a full disk" "kept.png: cannot write: File too large" \
  bash -c 'ulimit -f 1; trap "" XFSZ; exec "$@"' - "$hairsketch" render "$scene" --out "$work/kept.png" --size 320x180
cmp -s "$work/kept.png" "$work/kept-before.png" && pass || fail "a failed save changed the picture before it"
[ -z "$(ls -A "$work" | grep 'kept.png.tmp')" ] && pass || fail "a failed save left a temporary file"

# SIGKILL in the middle of a save (at its fsync: the new picture written to the temporary, not yet
# renamed over the old one): the picture before is left as it was.
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0" LD_PRELOAD="$kill_at_fsync" \
  "$hairsketch" render "$scene" --out "$work/kept.png" --size 320x180 > "$work/out.txt" 2>&1
status=$?
[ "$status" -eq 137 ] && pass || fail "a save killed mid-way ends by SIGKILL (status $status)"
ls -A "$work" | grep -q '^\.kept\.png\.tmp-' && pass || fail "the kill came with the new picture in its temporary"
cmp -s "$work/kept.png" "$work/kept-before.png" && pass || fail "a save killed mid-way changed the picture before it"
rm -f "$work"/.kept.png.tmp-*

# A scene sized past the device's memory heap (600,000 strands at 16 render points a segment) is
# refused before anything is allocated, naming what it needs and the heap; the picture that was
# there is left as it was.
python3 - "$scene" "$work/huge.json" <<'PY'
import copy, json, sys
s = json.load(open(sys.argv[1]))
wisps = [dict(copy.deepcopy(w), strands=10000, seed=100 + 2 * k + i) for k in range(30) for i, w in enumerate(s["wisps"])]
s["wisps"], s["render"]["samplesPerSegment"] = wisps, 16
json.dump(s, open(sys.argv[2], "w"))
PY
expect_error "a scene past the device heap" "hair: 600000 strands with 163800000 render points need about" \
  "$hairsketch" render "$work/huge.json" --out "$work/kept.png" --size 64x64
grep -q "MiB of device memory, over the [0-9]* MiB heap of" "$work/out.txt" && pass || fail "the refusal names the heap"
cmp -s "$work/kept.png" "$work/kept-before.png" && pass || fail "a refused render changed the picture before it"

# Ctrl+C during a long command stops it between frames (exit 130): the frames written are whole
# PNGs, no temporary file is left, and an export that was stopped writes nothing.
"$hairsketch" play "$scene" --frames 5000 --out "$work/stopped" --size 64x64 > "$work/out.txt" 2>&1 &
pid=$!
for _ in $(seq 1 100); do [ -e "$work/stopped/frame-00003.png" ] && break; sleep 0.2; done
kill -INT "$pid"; wait "$pid"; status=$?
[ "$status" -eq 130 ] && pass || fail "an interrupted play exits 130, got $status"
grep -q "interrupted (SIGINT): after [0-9]* of 5000 frames: frame-00000.png to frame-[0-9]*.png in .* are whole" "$work/out.txt" && pass || { fail "an interrupted play says what it wrote"; cat "$work/out.txt"; }
last=$(ls "$work/stopped" | grep -c '^frame-.*\.png$')
[ "$last" -ge 4 ] && [ "$(ls -A "$work/stopped" | grep -vc '^frame-[0-9]*\.png$')" -eq 0 ] && pass || fail "only whole frames are left ($(ls -A "$work/stopped" | tail -3))"
python3 "$fixtures/png_check.py" "$work/stopped/frame-00000.png" "$work/stopped/$(ls "$work/stopped" | tail -1)" 0 0 1 1 > /dev/null && pass || fail "the last frame written is a whole PNG"
"$hairsketch" export "$scene" --frame 100000 --out "$work/stopped.hair" > "$work/out.txt" 2>&1 &
pid=$!
sleep 3; kill -INT "$pid"; wait "$pid"; status=$?
[ "$status" -eq 130 ] && [ ! -e "$work/stopped.hair" ] && pass || fail "an interrupted export exits 130 and writes nothing (status $status)"
grep -q "was not written" "$work/out.txt" && pass || fail "an interrupted export says nothing was written"

# The documented largest field resolution passes lavapipe's 128 MiB binding: refused, naming the
# field, the limit and what fits.
sed 's/"spiralStepDegrees": 30.0,/"spiralStepDegrees": 30.0, "physics": {"enabled": true, "fieldResolution": 256},/' "$scene" > "$work/field.json"
expect_error "a field past one binding" "physics.fieldResolution 256: the force field cells need" "$hairsketch" play "$work/field.json" --frames 1 --out "$work/field" --size 64x64
grep -q "maxStorageBufferRange of 128 MiB" "$work/out.txt" && grep -q "at most [0-9]* fits" "$work/out.txt" && pass || fail "the refusal names the limit and what fits"
[ ! -e "$work/soft/frame-00000.png" ] && pass || fail "a refused play wrote a frame"
[ -z "$(ls -A "$work/soft" 2>/dev/null)" ] && pass || fail "a refused play wrote into its folder"
# Compute strands whose per-pixel sums pass one binding: refused, naming the limit and the largest picture.
expect_error "compute strands past one binding" "picture of compute strands needs 150 MiB" "$hairsketch" render "$scene" \
  --out "$work/sums.png" --size 2560x2560 --strand-primitive compute
grep -q "maxStorageBufferRange of 128 MiB" "$work/out.txt" && grep -q "at most [0-9]* pixels (2364x2364" "$work/out.txt" && pass || fail "the refusal names the limit and the largest picture"
[ ! -e "$work/sums.png" ] && pass || fail "a refused render wrote a picture"
expect_error "bad size" "--size" "$hairsketch" render "$scene" --out "$work/small.png" --size 12xfoo
# Options are read strictly: nothing but decimal digits where a number goes.
for size in " 64x36" "64X36" "+64x36" "64x36 " "64x-36"; do
  expect_error "loose size \"$size\"" "--size: expected WIDTHxHEIGHT" "$hairsketch" render "$scene" --out "$work/small.png" --size "$size"
done
expect_error "hex frame" '--frame: expected a decimal integer, got "0x10"' "$hairsketch" export "$scene" --frame 0x10 --out "$work/x.hair"
expect_error "negative frame" "--frame: expected an integer in [0, 100000], got -1" "$hairsketch" export "$scene" --frame -1 --out "$work/x.hair"
expect_error "negative frames" "--frames: expected an integer in [1, 100000], got -1" "$hairsketch" play "$scene" --frames -1 --out "$work/neg"
expect_error "signed count" '--frames: expected a decimal integer, got "+3"' "$hairsketch" demo --out "$work/d" --frames +3
expect_error "device named by the flag" 'does not match --device="nosuch"' "$hairsketch" --device nosuch render "$scene" --out "$work/small.png" --size 64x64
expect_error "unwritable output" "cannot write" "$hairsketch" render "$scene" --out "$work/no/such/folder/x.png" --size 64x64
cmp -s "$work/small.png" "$work/keep.png" && pass || fail "failed renders left the previous picture untouched"

# Malformed files that once crashed or hung the program (docs/reliability.md): refused by file and
# place, quickly. The fuzz regression tests run the readers on them too; these run the program.
regressions="$fixtures/../fuzz/regressions"
python3 -c 'import sys; d = 200000; sys.stdout.write("{\"format\": \"hairsketch-scene\", \"version\": 1, \"wisps\": " + "[" * d + "]" * d + "}")' > "$work/deep.json"
expect_error "deeply nested scene" "$work/deep.json: byte 117: JSON nested deeper than 64 levels" timeout 60 "$hairsketch" info "$work/deep.json"
cp "$regressions/ply/zero_byte_element.ply" "$work/"
echo '{"format": "hairsketch-scene", "version": 1, "head": {"kind": "ply", "path": "zero_byte_element.ply"}, "wisps": []}' > "$work/junk.json"
expect_error "PLY element of no properties" "zero_byte_element.ply:9: element 'junk' has 100000000000 records but no properties" timeout 60 "$hairsketch" info "$work/junk.json"
cp "$regressions/ply/duplicate_vertex_element.ply" "$work/"
sed 's/zero_byte_element/duplicate_vertex_element/' "$work/junk.json" > "$work/twice.json"
expect_error "PLY vertices declared twice" "duplicate_vertex_element.ply:16: element 'vertex' declared a second time" timeout 60 "$hairsketch" info "$work/twice.json"
expect_error "cyHair counts that wrap" "wrapping_default_segments.hair: byte 16: 4294967280 strands" timeout 60 "$hairsketch" import "$regressions/cyhair/wrapping_default_segments.hair" --head "$regressions/ply/zero_byte_element.ply" --out "$work/wrap.json"
[ ! -e "$work/wrap.json" ] && pass || fail "a refused import wrote its scene"

finish cli
