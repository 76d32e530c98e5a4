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
work=$(mktemp -d)
display=":$((90 + RANDOM % 400))"
Xvfb "$display" -screen 0 1024x768x24 -nolisten tcp > "$work/xvfb.log" 2>&1 &
xvfb=$!
trap 'kill $xvfb 2> /dev/null; rm -rf "$work"' EXIT
export DISPLAY="$display"
for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X${display#:}" ] && break; sleep 0.1; done
failures=0
passes=0
pass() { passes=$((passes + 1)); }
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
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
ev = []
f = stroke(ev, 2, 0, 0.5)
ev.append({"frame": f, "type": "screenshot", "path": "one.png"})
f = stroke(ev, f + 1, -45, 0.8)
ev.append({"frame": f, "type": "screenshot", "path": "two.png"})
ev.append({"frame": f + 1, "type": "key", "key": "ctrl+z"})
ev.append({"frame": f + 3, "type": "screenshot", "path": "undone.png"})
ev.append({"frame": f + 4, "type": "key", "key": "2"})  # physics mode: the hair animates
ev.append({"frame": f + 8, "type": "key", "key": "1"})
ev.append({"frame": f + 9, "type": "save", "path": "saved.json"})
ev.append({"frame": f + 10, "type": "quit"})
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
for f in one.png two.png undone.png saved.json; do [ -s "$f" ] && pass || fail "the session wrote $f"; done
# The second stroke drew hair to the left of the first, and only there.
read -r _ inside _ outside <<< "$(python3 "$fixtures/png_check.py" one.png two.png 272 109 390 249)"
echo "second stroke: $inside pixels changed around it, $outside elsewhere"
[ "${inside:-0}" -gt 300 ] && pass || fail "hair where the second stroke went ($inside pixels changed)"
[ "${outside:-1}" -lt 200 ] && pass || fail "nothing changed away from the second stroke ($outside pixels)"
cmp -s one.png undone.png && pass || fail "undo took the second stroke away, and only it"
grep -q "mode: physics" draw.log && pass || fail "the session switched to physics mode"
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

echo "desktop: $passes passed, $failures failed"
[ "$failures" -eq 0 ]
