#!/usr/bin/env bash
# Window frames measured: replays scripted sessions through the real sketching window under Xvfb
# on the demo hairstyle at 1280x720, with the frame budget on (--lod auto, --fps 30), and prints
# each phase's frame time (median, 95th percentile), GPU time and level of detail (FrameReport):
# idle, a stroke drawn over the whole hairstyle, orbiting, the picture settling after the orbit,
# physics mode, and key-frame playback (the demo's key-frame hairstyle).
#   scripts/bench_window.sh [build/app/hairsketch] [OUT_DIR]
set -euo pipefail
hairsketch=$(realpath "${1:-build/app/hairsketch}")
out=$(realpath -m "${2:-window-bench}")
mkdir -p "$out"
command -v Xvfb > /dev/null || { echo "bench_window: Xvfb is not installed (Debian: apt-get install xvfb)" >&2; exit 1; }
source "$(dirname "$0")/xvfb.sh"
start_xvfb "$out/xvfb.log"
trap 'kill $xvfb 2> /dev/null' EXIT

"$hairsketch" demo --out "$out/scene" --frames 0 --key-frames 1 --headless --scene-out "$out/demo.json" > /dev/null

python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
ev, f = [], 2
def mark(name):
    ev.append({"frame": f, "type": "mark", "name": name})
# The sketching session: idle, a stroke across the hairstyle, an orbit, the picture settling.
mark("idle"); f += 30
mark("stroke")
for i in range(60):
    ev.append({"frame": f, "type": "down" if i == 0 else "up" if i == 59 else "move",
               "x": 560 + 3 * i, "y": 150 + 2 * i, "pressure": 0.6})
    f += 1
f += 5
mark("orbit")
ev.append({"frame": f, "type": "orbit-down", "x": 640, "y": 360})
for i in range(60):
    f += 1
    ev.append({"frame": f, "type": "move", "x": 640 + 6 * (i + 1), "y": 360})
ev.append({"frame": f + 1, "type": "orbit-up", "x": 1000, "y": 360})
f += 2
mark("settle"); f += 30
ev.append({"frame": f, "type": "key", "key": "2"}); f += 1
mark("physics"); f += 90
ev.append({"frame": f, "type": "quit"})
json.dump({"events": ev}, open(f"{out}/session.json", "w"))
# Key-frame playback of the key-frame demo.
ev = [{"frame": 2, "type": "key", "key": "3"}, {"frame": 3, "type": "mark", "name": "keyframes"},
      {"frame": 93, "type": "quit"}]
json.dump({"events": ev}, open(f"{out}/keyframes.json", "w"))
PY

run() { # scene script report
  "$hairsketch" sketch "$1" --size 1280x720 --lod auto --fps 30 --no-vsync --script "$2" \
    --recovery "$out/recovery.json" --frame-report "$3" | sed -n '/^phase/,/^frame report/p'
}
lscpu | sed -n 's/^Model name: *//p' | sed 's/^/cpu: /'
run "$out/demo.json" "$out/session.json" "$out/session-report.json"
run "$out/demo-keyframes.json" "$out/keyframes.json" "$out/keyframes-report.json" | tail -n +2
