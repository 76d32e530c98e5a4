#!/usr/bin/env python3
"""The tables of docs/performance.md from a `hairsketch bench --json` run.

    scripts/bench_tables.py bench.json [--rows PREFIX ...]

Prints, as Markdown: the run's device and figures, one line per row (frame time, CPU reference,
ratios, stretch, closest render point) and one line per row of per-pass GPU medians with their
multiple of the copy floor, the CPU reference's ratio and what limits the pass. Rows can be
chosen by name prefix. Nothing is computed that the run did not measure.
"""
import argparse
import json
import sys


def thousands(n):
    return f"{n:,}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("json")
    parser.add_argument("--rows", nargs="*", default=[], help="only rows whose name starts with one of these")
    args = parser.parse_args()
    run = json.load(open(args.json))
    if run.get("format") != "hairsketch-bench":
        sys.exit(f"{args.json}: not a hairsketch bench run")
    rows = [r for r in run["rows"] if not args.rows or any(r["name"].startswith(p) for p in args.rows)]

    floor = run["bandwidthFloor"]["gbPerSecond"]
    triad = run["hostTriad"]["gbPerSecond"]
    d = run["dispatchOverhead"]
    print(f"- Device: **{run['device']}**, {run['driver']}, Vulkan {run['vulkanApi']}, subgroup size {run['subgroupSize']}.")
    v = run["variant"]
    print(f"- Variant: workgroup size {v.get('workgroupSize')}, collision {v.get('collision')}, formation {v.get('formation')}; "
          f"{run['warmupFrames']} warm-up + {run['frames']} measured frames per row; CPU reference {run['cpuFrames']} frames "
          f"on {run['cpuThreads']} threads.")
    print(f"- Bandwidth floor: **{floor:.2f} GB/s**. Host memory (C++ triad): **{triad:.1f} GB/s**; the floor is "
          f"{floor / triad:.2f}x of it.")
    print(f"- Dispatch overhead: {d['msPerDispatch']:.3f} ms a dispatch alone, {d['msPerDispatchWithBarrier']:.3f} ms with a "
          f"barrier, {d['msPerDispatchWithBarrierAndTimestamp']:.3f} ms with a barrier and a timestamp.")
    budget = run.get("realTimeBudget")
    if budget:
        print(f"- Real-time budget: **{thousands(int(budget['fullStrandsAt60Hz']))} full strands of 32 points at 60 Hz** "
              f"(from `{budget['fromRow']}`).")
    print()
    print("| row | strands | pts/strand | render pts | masses | batches | frame ms (min–max) | CPU ms | CPU/GPU | ns/pt/step | stretch % | closest render pt mm (margin) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        if r["skipped"]:
            print(f"| {r['name']} | {thousands(r['strands'])} | {r['pointsPerStrand']} | {thousands(r['renderPoints'])} | | | "
                  f"skipped: {r['skipped']} | | | | | |")
            continue
        f = r["frame"]
        cpu = r.get("cpuFrameMs")
        ratio = f"{cpu / f['medianMs']:.2f}" if cpu else "–"
        ns = f"{r['nsPerPointStep']:.0f}" if r.get("nsPerPointStep") else "–"
        stretch = f"{r['stretchPercent']:.3f}" if r.get("stretchPercent") is not None else "–"
        closest = f"{1e3 * r['headDistance']:.3f} ({1e3 * r['renderMargin']:.3f})" if r.get("headDistance") is not None else "–"
        print(f"| {r['name']} | {thousands(r['strands'])} | {r['pointsPerStrand']} | {thousands(r['renderPoints'])} | "
              f"{thousands(r['masses'])} | {r['batches']} | {f['medianMs']:.2f} ({f['minMs']:.2f}–{f['maxMs']:.2f}) | "
              f"{(f'{cpu:.2f}' if cpu else '–')} | {ratio} | {ns} | {stretch} | {closest} |")
    print()
    names = []
    for r in rows:
        for p in r.get("passes", []):
            if p["name"] not in names:
                names.append(p["name"])
    order = [p["name"] for p in run.get("passTable", [])]
    names.sort(key=lambda n: order.index(n) if n in order else len(order))
    print("GPU median ms per pass (× floor = time / (compulsory bytes at the floor); c = CPU reference time / GPU time; "
          "limit: **d**ispatch, **b**andwidth, **c**ompute):")
    print()
    print("| row | " + " | ".join(names) + " |")
    print("|---|" + "---:|" * len(names))
    for r in rows:
        if r["skipped"]:
            continue
        cells = []
        for n in names:
            p = next((p for p in r["passes"] if p["name"] == n), None)
            if not p:
                cells.append("")
                continue
            cell = f"{p['gpu']['medianMs']:.2f}"
            if p.get("bytes"):
                cell += f" ×{p['floorRatio']:.1f}"
            if p.get("cpuMs"):
                cell += f" c{p['cpuMs'] / p['gpu']['medianMs']:.1f}"
            if p.get("limit"):
                cell += f" {p['limit'][0]}"
            cells.append(cell)
        print(f"| {r['name']} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
