#!/usr/bin/env bash
# The sketching window end to end under Xvfb on lavapipe, driven by replayed input scripts: strokes
# drawn with the pen (mouse) become hair where they went, undo takes the last one away, the saved
# scene reloads to the same wisps, and a session killed with SIGKILL comes back from its recovery
# file with every stroke finished before the kill. The validation layer is on; any message fails.
# Usage: desktop_test.sh PATH/TO/hairsketch FOLDER/WITH/sketch_scene.json
set -u
hairsketch=$(realpath "$1")
fixtures=$(realpath "$2")
if ! command -v Xvfb > /dev/null; then
  echo "SKIP: Xvfb is not installed (Debian: apt-get install xvfb); the window cannot be tested"
  exit 0
fi
source "$(dirname "$0")/common.sh"
source "$(dirname "$0")/../../scripts/xvfb.sh"
start_xvfb "$work/xvfb.log"
trap 'kill $xvfb 2> /dev/null; rm -rf "$work"' EXIT
cd "$work" || exit 1

# Scripts: two strokes of the small scene's first wisp (the second 45 pixels to the left), in a
# 640x360 window on the scene's camera.
python3 - "$fixtures/small_scene.json" <<'EOF'
import json, sys
samples = json.load(open(sys.argv[1]))["wisps"][0]["stroke"]["samples"]
def stroke(events, frame, dx, pressure):
    for i, s in enumerate(samples):
        kind = "down" if i == 0 else "up" if i == len(samples) - 1 else "move"
        events.append({"frame": frame, "type": kind, "x": s["x"] / 2 + dx, "y": s["y"] / 2, "pressure": pressure})
        frame += 1
    return frame + 2
ev = [{"frame": 1, "type": "screenshot", "path": "bare.png"}]
f = stroke(ev, 2, 0, 0.5)
ev.append({"frame": f, "type": "screenshot", "path": "one.png"})
f = stroke(ev, f + 1, -45, 0.8)
ev.append({"frame": f, "type": "screenshot", "path": "two.png"})
ev.append({"frame": f + 1, "type": "key", "key": "ctrl+z"})
ev.append({"frame": f + 3, "type": "screenshot", "path": "undone.png"})
ev.append({"frame": f + 4, "type": "key", "key": "2"})  # physics mode: the hair animates
for i, x in enumerate(range(250, 450, 40)):  # a gust drawn across the hair, left to right
    ev.append({"frame": f + 6 + i, "type": "down" if i == 0 else "up" if x + 40 >= 450 else "move", "x": x, "y": 200})
# The gust is part of the scene: the simulation starts again from rest with it.
ev.append({"frame": f + 13, "type": "screenshot", "path": "physics-start.png"})
ev.append({"frame": f + 45, "type": "screenshot", "path": "physics-later.png"})
ev.append({"frame": f + 46, "type": "key", "key": "1"})
ev.append({"frame": f + 47, "type": "save", "path": "saved.json"})
ev.append({"frame": f + 48, "type": "quit"})
json.dump({"events": ev}, open("draw.json", "w"))
ev = []
f = stroke(ev, 2, 0, 0.5)
f = stroke(ev, f, -45, 0.8)
ev.append({"frame": 10 ** 9, "type": "quit"})  # never reached: the session is killed first
json.dump({"events": ev}, open("killed.json", "w"))
json.dump({"events": [{"frame": 2, "type": "save", "path": "recovered.json"}, {"frame": 3, "type": "quit"}]},
          open("recover.json", "w"))
EOF

if "$hairsketch" --validation sketch "$fixtures/sketch_scene.json" --size 640x360 --script draw.json \
    --recovery "$work/draw.recovery.json" > draw.log 2>&1; then pass; else fail "sketch session (exit $?)"; cat draw.log; fi
grep -q "\[vulkan" draw.log && fail "validation messages: $(grep -m3 '\[vulkan' draw.log)" || pass
for f in bare.png one.png two.png undone.png saved.json; do [ -s "$f" ] && pass || fail "the session wrote $f"; done
# The bare head is drawn before any hair; the first stroke drew hair where it went, and only there.
read -r _ inside _ outside <<< "$(python3 "$fixtures/png_check.py" bare.png one.png 317 109 435 249)"
echo "first stroke: $inside pixels changed around it, $outside elsewhere"
[ "${inside:-0}" -gt 300 ] && [ "${outside:-1}" -lt 200 ] && pass || fail "the first stroke's hair on the bare head"
# The second stroke drew hair to the left of the first, and only there.
read -r _ inside _ outside <<< "$(python3 "$fixtures/png_check.py" one.png two.png 272 109 390 249)"
echo "second stroke: $inside pixels changed around it, $outside elsewhere"
[ "${inside:-0}" -gt 300 ] && pass || fail "hair where the second stroke went ($inside pixels changed)"
[ "${outside:-1}" -lt 200 ] && pass || fail "nothing changed away from the second stroke ($outside pixels)"
cmp -s one.png undone.png && pass || fail "undo took the second stroke away, and only it"
grep -q "mode: physics" draw.log && pass || fail "the session switched to physics mode"
read -r _ a _ b <<< "$(python3 "$fixtures/png_check.py" physics-start.png physics-later.png 0 0 0 0)"
echo "physics mode: $((a + b)) pixels changed as the hair moved"
[ $((a + b)) -gt 50 ] && pass || fail "the hair moves in physics mode ($((a + b)) pixels changed)"
python3 -c 'import json,sys; sys.exit(len(json.load(open("saved.json")).get("forceStrokes", [])) != 1)' &&
  pass || fail "the gust drawn in physics mode is a force stroke of the saved scene"
"$hairsketch" info saved.json > info.txt 2>&1 && pass || fail "the saved scene loads"
grep -q "^wisps: 1 " info.txt && pass || fail "the saved scene has the one wisp left after undo: $(grep wisps info.txt)"
python3 - "$fixtures/small_scene.json" saved.json <<'EOF' && pass || fail "the saved wisp is the drawn stroke"
import json, sys
drawn = json.load(open(sys.argv[1]))["wisps"][0]["stroke"]["samples"]
saved = json.load(open(sys.argv[2]))["wisps"][0]["stroke"]["samples"]
assert len(saved) == len(drawn), (len(saved), len(drawn))
for d, s in zip(drawn, saved):
    assert abs(s["x"] - d["x"] / 2) < 1e-3 and abs(s["y"] - d["y"] / 2) < 1e-3, (s, d)
EOF

# The hair grows under the pen: a screenshot while the stroke is a third drawn shows hair along that
# third and not yet below it; the last picture before the pen lifts is the wisp it becomes. Then a
# second stroke, Ctrl+click on the first wisp selects it and Delete removes it (not the last one
# drawn); a click on nothing selects nothing; the window is resized and the picture follows.
python3 - "$fixtures/small_scene.json" <<'EOF'
import json, sys
s = [(p["x"] / 2, p["y"] / 2) for p in json.load(open(sys.argv[1]))["wisps"][0]["stroke"]["samples"]]
ev = [{"frame": 1, "type": "screenshot", "path": "grow-bare.png"},
      {"frame": 2, "type": "down", "x": s[0][0], "y": s[0][1], "pressure": 0.5},
      {"frame": 3, "type": "move", "x": s[1][0], "y": s[1][1], "pressure": 0.5},
      {"frame": 4, "type": "move", "x": s[2][0], "y": s[2][1], "pressure": 0.5},
      {"frame": 5, "type": "screenshot", "path": "grow-third.png"}]
f = 6
for x, y in s[3:]:
    ev.append({"frame": f, "type": "move", "x": x, "y": y, "pressure": 0.5})
    f += 1
ev.append({"frame": f, "type": "screenshot", "path": "grow-live.png"})  # the last frame before the pen lifts
ev.append({"frame": f + 1, "type": "up", "x": s[-1][0], "y": s[-1][1], "pressure": 0.5})  # no new sample
ev.append({"frame": f + 3, "type": "screenshot", "path": "grow-kept.png"})
f += 4
for i, (x, y) in enumerate(s):
    kind = "down" if i == 0 else "up" if i == len(s) - 1 else "move"
    ev.append({"frame": f, "type": kind, "x": x - 45, "y": y, "pressure": 0.8})
    f += 1
ev.append({"frame": f + 1, "type": "pick", "x": 20, "y": 340})
ev.append({"frame": f + 2, "type": "pick", "x": s[2][0] + 2, "y": s[2][1]})
ev.append({"frame": f + 3, "type": "key", "key": "delete"})
ev.append({"frame": f + 5, "type": "save", "path": "picked.json"})
# A key frame: the window shows the key strokes edit, with the stroke drawn on it.
ev.append({"frame": f + 6, "type": "key", "key": "k"})
ev.append({"frame": f + 8, "type": "screenshot", "path": "key1-before.png"})
f += 9
for i, (x, y) in enumerate(s):
    kind = "down" if i == 0 else "up" if i == len(s) - 1 else "move"
    ev.append({"frame": f, "type": kind, "x": x, "y": y, "pressure": 0.5})
    f += 1
ev.append({"frame": f + 2, "type": "screenshot", "path": "key1-after.png"})
ev.append({"frame": f + 3, "type": "resize", "width": 800, "height": 450})
ev.append({"frame": f + 7, "type": "screenshot", "path": "resized.png"})
ev.append({"frame": f + 8, "type": "quit"})
json.dump({"events": ev}, open("grow.json", "w"))
EOF
if "$hairsketch" --validation sketch "$fixtures/sketch_scene.json" --size 640x360 --script grow.json \
    --recovery "$work/grow.recovery.json" > grow.log 2>&1; then pass; else fail "growing session (exit $?)"; cat grow.log; fi
grep -q "\[vulkan" grow.log && fail "validation messages: $(grep -m3 '\[vulkan' grow.log)" || pass
read -r _ upper _ _ <<< "$(python3 "$fixtures/png_check.py" grow-bare.png grow-third.png 317 109 435 192)"
read -r _ lower _ _ <<< "$(python3 "$fixtures/png_check.py" grow-bare.png grow-third.png 317 205 435 249)"
read -r _ lowerKept _ _ <<< "$(python3 "$fixtures/png_check.py" grow-bare.png grow-kept.png 317 205 435 249)"
echo "a third drawn: $upper pixels of hair along it, $lower below it (the finished wisp: $lowerKept)"
[ "${upper:-0}" -gt 300 ] && pass || fail "hair under the pen while the stroke is drawn ($upper pixels)"
[ "${lowerKept:-0}" -gt 100 ] && [ "${lower:-1}" -lt $((${lowerKept:-0} / 4)) ] && pass ||
  fail "no hair yet where the pen has not been ($lower pixels; $lowerKept when finished)"
read -r _ a _ b <<< "$(python3 "$fixtures/png_check.py" grow-live.png grow-kept.png 0 0 0 0)"
echo "the live wisp against the wisp it became: $((a + b)) pixels differ"
[ $((a + b)) -lt 20 ] && pass || fail "the live wisp is the wisp the stroke becomes ($((a + b)) pixels differ)"
grep -q "no wisp at (20, 340)" grow.log && pass || fail "a click on nothing selects nothing"
grep -q "wisp 0 selected" grow.log && grep -q "wisp 0 deleted" grow.log && pass ||
  fail "Ctrl+click selected the first wisp and Delete removed it"
python3 - picked.json <<'EOF' && pass || fail "Delete removed the picked wisp, not the last one"
import json, sys
wisps = json.load(open(sys.argv[1]))["wisps"]
assert len(wisps) == 1, len(wisps)
assert abs(wisps[0]["stroke"]["samples"][0]["x"] - (342.5 - 45)) < 1e-3, wisps[0]["stroke"]["samples"][0]
EOF
read -r _ a _ b <<< "$(python3 "$fixtures/png_check.py" key1-before.png key1-after.png 317 109 435 249)"
echo "a stroke on key 1: $a pixels changed around it, $b elsewhere"
[ "${a:-0}" -gt 300 ] && [ "${b:-1}" -lt 200 ] && pass || fail "sketch mode shows the key frame strokes edit"
python3 - resized.png "$fixtures" <<'EOF' && pass || fail "the picture follows the resized window"
import sys
sys.path.insert(0, sys.argv[2])
from png_check import read_png
width, height, rows = read_png(sys.argv[1])
assert (width, height) == (800, 450), (width, height)
dark = sum(1 for r in rows for x in range(width) if sum(r[4 * x:4 * x + 3]) < 3 * 100)
assert dark > 300, dark  # the remaining wisp is drawn
EOF
grep -q "window: 800x450" grow.log && pass || fail "the window reported its new size"

# More hair than one storage binding holds (here 14.6 MB of render points against a 4 MiB limit;
# lavapipe's own is 128 MiB): the window draws it in batches, as render, play and bench do, and the
# stroke that passes the limit is kept.
python3 - saved.json <<'EOF'
import json, sys
scene = json.load(open(sys.argv[1]))  # the first session's: one wisp drawn in this window
wisp = scene["wisps"][0]
scene["wisps"] = []
scene["forceStrokes"] = []
for k in range(7):  # 7 x 2,000 strands of 65 render points: 14.6 MB
    w = json.loads(json.dumps(wisp))
    w["strands"] = 2000
    w["seed"] = k + 1
    scene["wisps"].append(w)
json.dump(scene, open("heavy.json", "w"))
ev = []
for i, s in enumerate(wisp["stroke"]["samples"]):
    kind = "down" if i == 0 else "up" if i == len(wisp["stroke"]["samples"]) - 1 else "move"
    ev.append({"frame": 3 + i, "type": kind, "x": s["x"] - 30, "y": s["y"], "pressure": 0.5})
ev.append({"frame": 20, "type": "save", "path": "heavy-saved.json"})
ev.append({"frame": 21, "type": "quit"})
json.dump({"events": ev}, open("heavy-script.json", "w"))
# A recovery file whose one wisp is larger than 1 MiB of render points on its own.
small = json.loads(json.dumps(scene))
small["wisps"] = [json.loads(json.dumps(wisp))]
small["wisps"][0]["strands"] = 1100  # 1,100 x 65 x 16 bytes: 1.14 MB
json.dump(small, open("oversized-recovery.json", "w"))
json.dump({"events": [{"frame": 3, "type": "key", "key": "r"}, {"frame": 8, "type": "save", "path": "oversized-saved.json"},
                      {"frame": 9, "type": "quit"}]}, open("oversized-script.json", "w"))
EOF
if "$hairsketch" sketch heavy.json --size 640x360 --max-binding-mib 4 --script heavy-script.json \
    --recovery "$work/heavy.recovery.json" > heavy.log 2>&1; then pass; else fail "session over the binding limit (exit $?)"; tail -5 heavy.log; fi
python3 -c 'import json,sys; sys.exit(len(json.load(open("heavy-saved.json"))["wisps"]) != 8)' &&
  pass || fail "the stroke past one binding is kept and saved"
grep -qE "batches: [4-9]" heavy.log && pass || { fail "the hair past the limit was drawn in batches"; grep batches heavy.log; }

# An edit the GPU cannot take (here: a wisp larger than the binding limit given, opened from the
# recovery file with R) is taken back with the reason; the session goes on and nothing is lost.
if "$hairsketch" sketch "$fixtures/sketch_scene.json" --size 640x360 --max-binding-mib 1 --script oversized-script.json \
    --recovery oversized-recovery.json > oversized.log 2>&1; then pass; else fail "oversized session (exit $?)"; tail -5 oversized.log; fi
grep -q '"open recovery" was taken back: wisps\[0\]: does not fit one storage binding of 1048576 bytes' oversized.log &&
  pass || { fail "the oversized recovery was taken back with the reason"; grep -i "taken back\|error" oversized.log; }
python3 - "$fixtures/sketch_scene.json" <<'EOF' && pass || fail "the hairstyle before the edit is kept and saved"
import json, sys
sys.exit(len(json.load(open("oversized-saved.json"))["wisps"]) != len(json.load(open(sys.argv[1]))["wisps"]))
EOF

# Killed mid-session: the recovery file holds both finished strokes.
"$hairsketch" sketch "$fixtures/sketch_scene.json" --size 640x360 --script killed.json \
  --recovery "$work/killed.recovery.json" > killed.log 2>&1 &
session=$!
for _ in $(seq 600); do
  if [ -s killed.recovery.json ] &&
     python3 -c 'import json,sys; sys.exit(len(json.load(open("killed.recovery.json"))["wisps"]) != 2)' 2> /dev/null; then
    break
  fi
  sleep 0.1
done
kill -KILL "$session" 2> /dev/null
wait "$session" 2> /dev/null
[ -s killed.recovery.json ] && pass || fail "autosave wrote the recovery file before the kill"; cat killed.log | tail -3
"$hairsketch" sketch "$fixtures/sketch_scene.json" --size 640x360 --script recover.json --recover \
  --recovery "$work/killed.recovery.json" > recover.log 2>&1 && pass || { fail "the next session recovers"; cat recover.log; }
python3 -c 'import json,sys; sys.exit(len(json.load(open("recovered.json"))["wisps"]) != 2)' 2> /dev/null &&
  pass || fail "both strokes finished before the kill are back"
[ ! -e killed.recovery.json ] && pass || fail "saving the recovered work removes the recovery file"

# The pen: a recorded tablet report stream (the project's own generic digitizer descriptor, as in
# tests/cpu/HidTestDescriptors.h) replayed through the HID parser into the window. Pressure rises
# along the stroke and the pen leans 30 degrees; the second recording is unplugged mid-stroke.
python3 - "$fixtures/small_scene.json" <<'EOF2'
import json, struct, sys
descriptor = bytes([
    0x05, 0x0D, 0x09, 0x02, 0xA1, 0x01, 0x85, 0x02, 0x09, 0x20, 0xA1, 0x00, 0x09, 0x42, 0x09, 0x44, 0x09, 0x45,
    0x09, 0x3C, 0x09, 0x32, 0x15, 0x00, 0x25, 0x01, 0x75, 0x01, 0x95, 0x05, 0x81, 0x02, 0x95, 0x03, 0x81, 0x03,
    0xA4, 0x05, 0x01, 0x09, 0x30, 0x26, 0xFF, 0xFF, 0x35, 0x00, 0x46, 0x10, 0x27, 0x65, 0x13, 0x55, 0x0D, 0x75,
    0x10, 0x95, 0x01, 0x81, 0x02, 0x09, 0x31, 0x46, 0x6A, 0x18, 0x81, 0x02, 0x0B, 0x30, 0x00, 0x0D, 0x00, 0x26,
    0xFF, 0x0F, 0x75, 0x0C, 0x81, 0x02, 0xB4, 0x09, 0x3D, 0x09, 0x3E, 0x15, 0xC1, 0x25, 0x3F, 0x35, 0xA6, 0x45,
    0x5A, 0x65, 0x14, 0x55, 0x00, 0x75, 0x07, 0x95, 0x02, 0x81, 0x02, 0x75, 0x06, 0x95, 0x01, 0x81, 0x03, 0xC0, 0xC0])

def report(x, y, pressure, tilt_x, tip, in_range=True):
    # Bits: tip 0, in range 4; X 8..23, Y 24..39, pressure 40..51, tilt X 52..58, tilt Y 59..65.
    bits = (1 if tip else 0) | ((1 if in_range else 0) << 4)
    bits |= int(round(x * 65535)) << 8 | int(round(y * 65535)) << 24 | int(round(pressure * 4095)) << 40
    bits |= (int(round(tilt_x / 90 * 63)) & 0x7F) << 52
    return bytes([2]) + bits.to_bytes(9, "little")

samples = json.load(open(sys.argv[1]))["wisps"][0]["stroke"]["samples"]
def tablet(px, py):  # window pixels of the 640x360 window -> tablet 0..1 (10 x 6.25 in, centred band)
    band = 1.6 / (640 / 360)
    return px / 640, 0.5 - band / 2 + band * py / 360

def recording(path, unplug):
    out = bytearray(b"HSHIDREC" + struct.pack("<IHHI", 1, 0x1234, 1, len(descriptor)) + descriptor)
    t = 0.0
    def add(r):
        nonlocal t
        t += 0.008
        out.extend(struct.pack("<BdH", 1, t, len(r)) + r)
    x, y = tablet(samples[0]["x"] / 2, samples[0]["y"] / 2)
    add(report(x, y, 0.0, 30, False))  # hovering
    n = len(samples) if not unplug else len(samples) // 2
    for i, s in enumerate(samples[:n]):
        x, y = tablet(s["x"] / 2, s["y"] / 2)
        add(report(x, y, 0.2 + 0.7 * i / (len(samples) - 1), 30, True))
    if unplug:
        out.extend(struct.pack("<Bd", 2, t + 0.01))
    else:
        add(report(x, y, 0.0, 30, False))
        add(report(x, y, 0.0, 30, False, in_range=False))
    open(path, "wb").write(out)

recording("pen.hsrec", False)
recording("unplugged.hsrec", True)
json.dump({"events": [{"frame": 20, "type": "save", "path": "pen.json"}, {"frame": 21, "type": "quit"}]},
          open("pen-script.json", "w"))
json.dump({"events": [{"frame": 20, "type": "save", "path": "unplugged.json"}, {"frame": 21, "type": "quit"}]},
          open("unplugged-script.json", "w"))
EOF2
if "$hairsketch" --validation sketch "$fixtures/sketch_scene.json" --size 640x360 --tablet replay:pen.hsrec \
    --record-tablet again.hsrec --script pen-script.json --recovery "$work/pen.recovery.json" > pen.log 2>&1; then
  pass
else
  fail "tablet session (exit $?)"; cat pen.log
fi
cmp -s pen.hsrec again.hsrec && pass || fail "--record-tablet wrote the reports the session read"
grep -q "\[vulkan" pen.log && fail "validation messages with the tablet" || pass
python3 - pen.json <<'EOF2' && pass || fail "the pen's pressure and tilt reached the wisp"
import json, sys
samples = json.load(open(sys.argv[1]))["wisps"][0]["stroke"]["samples"]
pressure = [s["pressure"] for s in samples]
assert len(samples) >= 6, len(samples)
assert min(pressure) < 0.3 and max(pressure) > 0.85, (min(pressure), max(pressure))
assert all(abs(s.get("tiltX", 0) - 30) < 1.5 for s in samples), [s.get("tiltX") for s in samples]
EOF2
if "$hairsketch" sketch "$fixtures/sketch_scene.json" --size 640x360 --tablet replay:unplugged.hsrec \
    --script unplugged-script.json --recovery "$work/unplugged.recovery.json" > unplugged.log 2>&1; then pass; else fail "unplugged session (exit $?)"; cat unplugged.log; fi
grep -q "tablet: disconnected" unplugged.log && pass || fail "the session saw the tablet go"
python3 -c 'import json,sys; sys.exit(len(json.load(open("unplugged.json"))["wisps"]) != 1)' 2> /dev/null &&
  pass || fail "a stroke cut short by the unplug ends cleanly as a wisp"

# The mouse's tilt: the first session's first stroke drawn again with the mouse tilted 30 degrees
# (a mouse-tilt event, as the panel or Ctrl+wheel sets it) and 45 from its middle on. The saved
# samples carry the tilt, the hair frays where the upright stroke's did not, and a mouse tilt out of
# range is refused, naming the event and the field.
python3 - "$fixtures/small_scene.json" <<'EOF2'
import json, sys
samples = json.load(open(sys.argv[1]))["wisps"][0]["stroke"]["samples"]
ev = [{"frame": 1, "type": "mouse-tilt", "degrees": 30}]
for i, s in enumerate(samples):
    if i == len(samples) // 2:
        ev.append({"frame": 2 + i, "type": "mouse-tilt", "degrees": 45})
    kind = "down" if i == 0 else "up" if i == len(samples) - 1 else "move"
    ev.append({"frame": 2 + i, "type": kind, "x": s["x"] / 2, "y": s["y"] / 2, "pressure": 0.5})
f = 2 + len(samples) + 2
ev += [{"frame": f, "type": "screenshot", "path": "tilted.png"}, {"frame": f + 1, "type": "save", "path": "tilted.json"},
       {"frame": f + 2, "type": "quit"}]
json.dump({"events": ev}, open("tilt.json", "w"))
json.dump({"events": [{"frame": 1, "type": "quit"}, {"frame": 2, "type": "mouse-tilt", "degrees": 120}]},
          open("bad-tilt.json", "w"))
EOF2
if "$hairsketch" --validation sketch "$fixtures/sketch_scene.json" --size 640x360 --script tilt.json \
    --recovery "$work/tilt.recovery.json" > tilt.log 2>&1; then pass; else fail "mouse tilt session (exit $?)"; cat tilt.log; fi
grep -q "\[vulkan" tilt.log && fail "validation messages with the mouse tilted" || pass
python3 - tilted.json <<'EOF2' && pass || fail "the mouse tilt reached the saved wisp's samples"
import json, sys
samples = json.load(open(sys.argv[1]))["wisps"][0]["stroke"]["samples"]
tilts = [(s.get("tiltX", 0), s.get("tiltY", 0)) for s in samples]
half = len(samples) // 2
assert all(t == (30, 0) for t in tilts[:half]) and all(t == (45, 0) for t in tilts[half:]), tilts
EOF2
read -r _ inside _ outside <<< "$(python3 "$fixtures/png_check.py" one.png tilted.png 317 109 435 249)"
echo "the stroke drawn tilted against upright: $inside pixels differ around it, $outside elsewhere"
[ "${inside:-0}" -gt 100 ] && [ "${outside:-1}" -lt 200 ] && pass || fail "the tilted mouse stroke frays its hair"
if "$hairsketch" sketch "$fixtures/sketch_scene.json" --size 640x360 --script bad-tilt.json \
    --recovery "$work/bad-tilt.recovery.json" > bad-tilt.log 2>&1; then fail "a mouse tilt of 120 degrees was taken"; else pass; fi
grep -q "bad-tilt.json: events\[1\].degrees: expected a number in \[0,90\], got 120" bad-tilt.log && pass ||
  fail "the refused mouse tilt names the event and the field: $(tail -2 bad-tilt.log)"

# The frame budget and the frame report: an orbit and physics with --lod auto, the phases named by
# marks; the report has both, with their frames timed and a level of detail in (0, 1].
python3 - <<'EOF2'
import json
ev = [{"frame": 2, "type": "mark", "name": "orbit"}, {"frame": 2, "type": "orbit-down", "x": 320, "y": 180}]
ev += [{"frame": 3 + i, "type": "move", "x": 320 + 5 * i, "y": 180} for i in range(10)]
ev += [{"frame": 13, "type": "orbit-up", "x": 370, "y": 180}, {"frame": 14, "type": "key", "key": "2"},
       {"frame": 15, "type": "mark", "name": "physics"}, {"frame": 30, "type": "quit"}]
json.dump({"events": ev}, open("budget.json", "w"))
EOF2
if "$hairsketch" --validation sketch "$fixtures/sketch_scene.json" --size 640x360 --lod auto --fps 30 --script budget.json \
    --frame-report report.json --recovery "$work/budget.recovery.json" > budget.log 2>&1; then pass; else fail "frame budget session (exit $?)"; cat budget.log; fi
grep -q "\[vulkan" budget.log && fail "validation messages with the frame budget" || pass
grep -q "level of detail auto, holding 30 fps" budget.log && pass || fail "the window said it holds 30 fps"
python3 - report.json <<'EOF2' && pass || fail "the frame report has the marked phases, timed"
import json, sys
report = json.load(open(sys.argv[1]))
phases = {p["phase"]: p for p in report["phases"]}
for name in ("orbit", "physics"):
    p = phases[name]
    assert p["frames"] >= 5 and p["medianMs"] > 0 and p["p95Ms"] >= p["medianMs"], p
    assert 0 < p["lowestLevel"] <= p["medianLevel"] <= 1, p
assert len(report["frames"]) >= 25, len(report["frames"])
EOF2
grep -q "^physics " budget.log && pass || fail "the frame report was printed"

finish desktop
