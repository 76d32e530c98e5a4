#!/usr/bin/env bash
# Window frames measured: `hairsketch bench --only window` (docs/performance.md, "Window frames"),
# its rows written as JSON beside the table, with the CPU model. The rows replay scripted sessions
# through the real sketching window on the demo hairstyle at 1280x720 with the frame budget on
# (--lod auto, --fps 30): idle, a stroke drawn over the whole hairstyle, orbiting, the picture
# settling after the orbit, physics mode, and key-frame playback (the demo's key-frame hairstyle).
# Without a display, bench starts an Xvfb server of its own.
#   scripts/bench_window.sh [build/app/hairsketch] [OUT_DIR]
set -euo pipefail
hairsketch=$(realpath "${1:-build/app/hairsketch}")
out=$(realpath -m "${2:-window-bench}")
mkdir -p "$out"
lscpu | sed -n 's/^Model name: *//p' | sed 's/^/cpu: /'
"$hairsketch" bench --only window --json "$out/window.json" | sed -n '/^window:/,$p'
