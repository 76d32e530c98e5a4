#!/usr/bin/env bash
# `hairsketch bench --quick` end to end: a well-formed table, JSON and CSV with every pass of every
# row present and no zero or negative time, an SVG plot, hair split into batches when a binding is
# made small, and bad options refused with a message naming them. Not a timed test: no figure is
# compared with a target.
# Usage: bench_test.sh PATH/TO/hairsketch
set -u
hairsketch="$1"
source "$(dirname "$0")/common.sh"

if "$hairsketch" bench --quick --json "$work/bench.json" --csv "$work/bench.csv" --plot "$work/bench.svg" \
    > "$work/table.txt" 2> "$work/progress.txt"; then pass; else fail "bench --quick (exit $?)"; cat "$work/progress.txt"; fi
for text in "device: " "bandwidth floor" "host memory" "dispatch overhead" "real-time budget" "table1-50x1250" "render-50x1250" "strands-1k" "full-1k" "GPU ms"; do
  grep -qF -- "$text" "$work/table.txt" && pass || fail "table shows \"$text\""
done

# check_json FILE [MIN_BATCHES]: every row ran, has every pass with a positive time, and names the device.
check_json() {
  python3 - "$1" "${2:-1}" <<'PY'
import json, sys
path, min_batches = sys.argv[1], int(sys.argv[2])
run = json.load(open(path))
errors = []
# The passes come from the program's one table (compute/gpu/Passes.h) and its frame recorder.
table = [p["name"] for p in run.get("passTable", [])]
if len(table) < 11 or len(set(table)) != len(table): errors.append(f"pass table: {table}")
if run.get("format") != "hairsketch-bench": errors.append("format")
if not run.get("device") or not run.get("driver"): errors.append("device or driver missing")
if not run["bandwidthFloor"]["gbPerSecond"] > 0: errors.append("bandwidth floor not positive")
if not run["hostTriad"]["gbPerSecond"] > 0 or run["hostTriad"]["threads"] < 1: errors.append("host triad missing")
d = run["dispatchOverhead"]
if not (d["dispatches"] > 0 and 0 < d["msPerDispatch"] and 0 < d["msPerDispatchWithBarrier"] and 0 < d["msPerDispatchWithBarrierAndTimestamp"]):
    errors.append(f"dispatch overhead: {d}")
if run["variant"]["collision"] != "sample": errors.append("collision variant not recorded")
if run["variant"]["formation"] != "fused": errors.append("formation variant not recorded")
if not run["rows"]: errors.append("no rows")
for row in run["rows"]:
    name = row["name"]
    if row["skipped"]: errors.append(f"{name}: skipped: {row['skipped']}"); continue
    for key in ("strands", "pointsPerStrand", "renderPoints", "gpuMemoryBytes"):
        if not row[key] > 0: errors.append(f"{name}: {key} = {row[key]}")
    if row["batches"] < min_batches: errors.append(f"{name}: {row['batches']} batches, expected >= {min_batches}")
    if not row["frame"]["medianMs"] > 0: errors.append(f"{name}: frame time {row['frame']['medianMs']}")
    # The render-point collision's quality bound: no render point closer than the margin - 0.1 mm.
    if row.get("headDistance") is None or not row["headDistance"] >= row["renderMargin"] - 1e-4:
        errors.append(f"{name}: closest render point {row.get('headDistance')}, margin {row['renderMargin']}")
    # What the frame recorder says the measured frames record, as timed: at most 4 passes (the strand
    # formation places the roots, the dynamics write the skeleton frames, the hybrid's in-betweens
    # its rest state), render rows with the picture.
    expected = row.get("framePasses", [])
    names = [p["name"] for p in row["passes"]]
    if names != expected: errors.append(f"{name}: timed passes {names}, the frame records {expected}")
    for p in expected:
        if p not in table: errors.append(f"{name}: pass '{p}' is not in the pass table")
    compute = [p for p in expected if p not in ("line strips", "render")]
    if len(compute) > 4 * row["batches"]: errors.append(f"{name}: {len(compute)} passes: {compute}")
    if name.endswith("-keyframes") and compute != ["key frames", "skeleton frames", "strand formation"] * row["batches"]:
        errors.append(f"{name}: {compute}")
    if name.endswith("-hybrid") and compute not in (["force field", "key frames", "dynamics", "strand formation"],
                                                    ["key frames", "dynamics", "strand formation"]):
        errors.append(f"{name}: {compute}")
    if row["group"] == "render" and expected[-1:] != ["render"]: errors.append(f"{name}: no render pass")
    # Lines rewrite their strips before each picture, timed as a pass of its own.
    if row["group"] == "render" and "-line" in name and expected[-2:] != ["line strips", "render"]:
        errors.append(f"{name}: no line strips pass before the render: {expected}")
    if row["group"] == "render" and "-line" in name and " line segments" not in row.get("picture", ""):
        errors.append(f"{name}: the picture does not say its line segments: {row.get('picture')}")
    for p in row["passes"]:
        for key in ("medianMs", "minMs", "maxMs"):
            if not p["gpu"][key] > 0: errors.append(f"{name}/{p['name']}: {key} = {p['gpu'][key]}")
        if p["name"] not in ("line strips", "render") and not p["bytes"] > 0: errors.append(f"{name}/{p['name']}: no bytes")
        if row["group"] != "render" and not (p["cpuMs"] or 0) > 0: errors.append(f"{name}/{p['name']}: no CPU time")
for e in errors: print(e)
sys.exit(1 if errors else 0)
PY
}
check_json "$work/bench.json" && pass || fail "bench.json is well formed with every pass timed"

# CSV: the header, then one line per row and pass (plus the frame) with a positive median.
python3 - "$work/bench.csv" <<'PY' && pass || fail "bench.csv is well formed"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert rows, "no lines"
for r in rows:
    assert float(r["median_ms"]) > 0, r
    assert r["device"] and r["row"] and r["pass"], r
assert any(r["pass"] == "frame" for r in rows)
PY
head -c 200 "$work/bench.svg" | grep -q "<svg" && grep -q "<polyline" "$work/bench.svg" && pass || fail "bench.svg is an SVG with lines"

# A binding limit of 1 MiB splits 1,000 strands (2 MB of render points) into batches, which all run.
if "$hairsketch" bench --quick --only strands-1k --max-binding-mib 1 --json "$work/split.json" > "$work/split.txt" 2>&1; then
  pass
  check_json "$work/split.json" 2 && pass || fail "split run has several batches and every pass"
else
  fail "bench with --max-binding-mib 1 (exit $?)"; cat "$work/split.txt"
fi

# The control-point collision variant runs and reports its closest render point (which may be
# nearer than the margin: that is what the variant measures).
if "$hairsketch" bench --quick --only strands-1k --collision control --no-cpu --json "$work/control.json" > "$work/control.txt" 2>&1; then
  python3 - "$work/control.json" <<'PY' && pass || fail "the control collision variant is recorded with its closest render point"
import json, sys
run = json.load(open(sys.argv[1]))
assert run["variant"]["collision"] == "control", run["variant"]
row = run["rows"][0]
assert row["headDistance"] is not None and row["headDistance"] > -1.0, row.get("headDistance")
assert [p["name"] for p in row["passes"]] == row["framePasses"], row["passes"]
PY
else
  fail "bench --collision control (exit $?)"; cat "$work/control.txt"
fi

# Window rows: the scripted sessions through the real window, under an Xvfb that bench starts
# itself when no display is set; without Xvfb either, the rows say why they were skipped.
grep -q "^window" "$work/table.txt" && fail "bench --quick has window rows" || pass
if command -v Xvfb > /dev/null; then
  if env -u DISPLAY -u WAYLAND_DISPLAY "$hairsketch" --validation bench --only window --json "$work/window.json" \
      > "$work/window.txt" 2> "$work/window.err"; then pass; else fail "bench --only window (exit $?)"; cat "$work/window.err"; fi
  grep -q "\[vulkan" "$work/window.err" && fail "validation messages: $(grep -m3 '\[vulkan' "$work/window.err")" || pass
  python3 - "$work/window.json" <<'PY' && pass || fail "the window rows are well formed"
import json, sys
run = json.load(open(sys.argv[1]))
assert run["rows"] == [], "window rows only"
w = run["window"]
assert w["skipped"] is None and "Xvfb" in w["display"], w
names = [r["name"] for r in w["rows"]]
assert names == ["window-idle", "window-stroke", "window-orbit", "window-settle", "window-physics", "window-keyframes"], names
for r in w["rows"]:
    assert r["frames"] >= 20 and 0 < r["medianMs"] <= r["p95Ms"], r
    assert 0 < r["lowestLevel"] <= r["medianLevel"] <= 1 and r["medianStrandsDrawn"] > 0, r
    assert isinstance(r["met"], bool) and r["target"], r
    # The window measures its density compensation while idle (sketch) or as playback starts (key
    # frames): every moving row below full density draws the widths measured.
    assert isinstance(r["measuredCompensation"], bool), r
    if r["phase"] in ("orbit", "physics", "keyframes") and r["medianLevel"] < 1: assert r["measuredCompensation"], r
    # The level's picture against the full ribbons': every row but settling, which ends at full density.
    q = r["quality"]
    assert (q is None) == (r["phase"] == "settle"), r
    assert q is None or (0 < q["coverage"] and 0 < q["ribbonCoverage"] and 0 <= q["meanColorDifference"] <= 1), q
    if q is not None and abs(q["coverageError"]) > 0.05 and r["phase"] != "idle": assert r["met"] is False, r
idle = w["rows"][0]
assert idle["medianLevel"] == 1 and idle["met"] is True, idle  # nothing moves: full density
PY
  grep -q "window-settle .*full density within 2 s" "$work/window.txt" && pass || fail "the table shows the window rows"
fi
if env -u DISPLAY -u WAYLAND_DISPLAY PATH=/nonexistent "$hairsketch" bench --only window-idle > "$work/nox.txt" 2>&1; then
  grep -q "skipped: no display is set and Xvfb is not installed" "$work/nox.txt" && pass || fail "window rows without a display say why"
else
  fail "bench --only window without a display (exit $?)"; cat "$work/nox.txt"
fi

expect_error "strands 0" "--strands" "$hairsketch" bench --quick --strands 0
expect_error "absurd strand count" "--strands" "$hairsketch" bench --quick --strands 99999999999 --json "$work/none.json"
expect_error "sub-steps 0" "--sub-steps" "$hairsketch" bench --quick --sub-steps 0
expect_error "iterations 1000" "--iterations" "$hairsketch" bench --quick --iterations 1000
expect_error "samples 99" "--samples" "$hairsketch" bench --quick --samples 99
expect_error "frames 0" "--frames" "$hairsketch" bench --quick --frames 0
expect_error "workgroup size 5000" "--workgroup-size" "$hairsketch" bench --quick --workgroup-size 5000
expect_error "unknown collision method" "--collision" "$hairsketch" bench --quick --collision fast
expect_error "unknown formation method" "--formation" "$hairsketch" bench --quick --formation fast
expect_error "unknown row" "no row" "$hairsketch" bench --quick --only no-such-row
expect_error "unknown variant" "--variant" "$hairsketch" bench --quick --variant fast
[ ! -e "$work/none.json" ] && pass || fail "a refused run writes no JSON"

finish bench_test
