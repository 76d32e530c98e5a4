#!/usr/bin/env bash
# hairsketch's full-strand step beside the Taichi peer of a simpler strand step, on the same Vulkan
# device, one after the other: prints both in ns per point per step and their ratio.
#
#   scripts/compare_taichi.sh [HAIRSKETCH] [ROW]
#
# HAIRSKETCH: the built binary (default build/app/hairsketch). ROW: the bench row, full-10k (default)
# or full-100k; Taichi runs as many strands of 32 points. The peer is ../shared/peers/peer_taichi.py
# beside this checkout (HS_PEER_DIR to point elsewhere); it needs Taichi and NumPy from PyPI, which
# this script installs into a virtual environment of its own (HS_PEER_VENV, default
# ~/.cache/hairsketch-peer-venv). Without the peer, or when PyPI cannot be reached, it says so and
# exits 0 having run nothing else: the comparison is a study, not a test.
set -euo pipefail
cd "$(dirname "$0")/.."

hairsketch="${1:-build/app/hairsketch}"
row="${2:-full-10k}"
case "$row" in
  full-10k) strands=10000 ;;
  full-50k) strands=50000 ;;
  full-100k) strands=100000 ;;
  *) echo "compare_taichi: row must be full-10k, full-50k or full-100k, got \"$row\"" >&2; exit 2 ;;
esac
[ -x "$hairsketch" ] || { echo "compare_taichi: no hairsketch binary at $hairsketch (build it first)" >&2; exit 2; }

peer_dir="${HS_PEER_DIR:-../shared/peers}"
if [ ! -f "$peer_dir/peer_taichi.py" ]; then
  echo "compare_taichi: skipped: no Taichi peer at $peer_dir/peer_taichi.py"
  exit 0
fi
venv="${HS_PEER_VENV:-${XDG_CACHE_HOME:-$HOME/.cache}/hairsketch-peer-venv}"
if [ ! -x "$venv/bin/python" ] || ! "$venv/bin/python" -c "import taichi, numpy" 2>/dev/null; then
  echo "compare_taichi: installing Taichi and NumPy from PyPI into $venv"
  if ! { python3 -m venv "$venv" && "$venv/bin/pip" install -q numpy taichi; }; then
    echo "compare_taichi: skipped: could not install Taichi from PyPI into $venv"
    exit 0
  fi
fi

export VK_DRIVER_FILES="${VK_DRIVER_FILES:-/usr/share/vulkan/icd.d/lvp_icd.x86_64.json}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

"$hairsketch" bench --only "$row" --frames 3 --no-cpu --json "$work/hairsketch.json" > "$work/hairsketch.txt"
"$venv/bin/python" "$peer_dir/peer_taichi.py" bench --n "$strands" --arch vulkan > "$work/taichi.json"

python3 - "$work/hairsketch.json" "$work/taichi.json" "$row" <<'PY'
import json, platform, sys
run = json.load(open(sys.argv[1]))
row = next(r for r in run["rows"] if r["name"] == sys.argv[3])
taichi = json.loads(open(sys.argv[2]).read().strip().splitlines()[-1])
ours, theirs = row["nsPerPointStep"], taichi["ns_per_vertex_step"]
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), platform.machine())
print(f"device: {run['device']} ({run['driver']}); CPU: {cpu}")
print(f"hairsketch {row['name']}: {ours:.1f} ns per point per step (Verlet, gravity, GSFS field, rest pulls, "
      f"{row['iterations']} sweeps, head collision every sweep (sampled in the first of a sub-step, linearized there for the others); {row['strands']:,} strands x 32), "
      f"largest stretch {row['stretchPercent']:.3f} %")
print(f"taichi {taichi.get('peer', 'taichi')}: {theirs:.1f} ns per point per step (Verlet, gravity, 4 sweeps, "
      f"sphere collision; {taichi.get('n', 0):,} strands x 32)")
print(f"hairsketch / taichi: {ours / theirs:.2f}x the time per point")
PY
