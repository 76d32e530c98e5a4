#!/usr/bin/env python3
"""Opens a hairsketch USD export with Pixar's own library (usd-core) and checks it against a cyHair
export of the same strands: one BasisCurves prim with the same curve counts, the same points at
every time sample (within --tolerance), per-vertex widths, and the expected number of time samples.
Exits 77 (skip) when pxr cannot be imported."""
import argparse
import struct
import sys

try:
    from pxr import Usd, UsdGeom
except ImportError:
    print("SKIP: pxr (pip install usd-core) is not available")
    sys.exit(77)


def read_hair(path):
    data = open(path, "rb").read()
    count, points, arrays = struct.unpack_from("<III", data, 4)
    if not arrays & 1:
        sys.exit(f"{path}: expected a segments array (hairsketch writes one)")
    offset = 128
    segments = struct.unpack_from(f"<{count}H", data, offset)
    offset += 2 * count
    xyz = struct.unpack_from(f"<{3 * points}f", data, offset)
    return [s + 1 for s in segments], [xyz[3 * i:3 * i + 3] for i in range(points)]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("usd")
    parser.add_argument("--hair", help="cyHair export of frame --hair-frame to compare points with")
    parser.add_argument("--hair-frame", type=int, default=0)
    parser.add_argument("--samples", type=int, default=0, help="expected time samples (0: none)")
    parser.add_argument("--tolerance", type=float, default=0.0)
    args = parser.parse_args()

    stage = Usd.Stage.Open(args.usd)
    if stage is None:
        sys.exit(f"{args.usd}: usd-core cannot open it")
    curves = [UsdGeom.BasisCurves(p) for p in stage.Traverse() if p.IsA(UsdGeom.BasisCurves)]
    if len(curves) != 1:
        sys.exit(f"{args.usd}: expected one BasisCurves prim, found {len(curves)}")
    c = curves[0]
    counts = list(c.GetCurveVertexCountsAttr().Get())
    samples = c.GetPointsAttr().GetTimeSamples()
    if len(samples) != args.samples:
        sys.exit(f"{args.usd}: expected {args.samples} time samples of points, found {len(samples)}")
    time = Usd.TimeCode(args.hair_frame) if samples else Usd.TimeCode.Default()
    points = c.GetPointsAttr().Get(time)
    widths = c.GetWidthsAttr().Get()
    if c.GetTypeAttr().Get() != "linear":
        sys.exit(f"{args.usd}: expected linear curves, got {c.GetTypeAttr().Get()}")
    if len(points) != sum(counts) or len(widths) != sum(counts) or c.GetWidthsInterpolation() != "vertex":
        sys.exit(f"{args.usd}: {sum(counts)} curve vertices but {len(points)} points and {len(widths)} "
                 f"{c.GetWidthsInterpolation()} widths")
    for t in samples:
        if len(c.GetPointsAttr().Get(t)) != sum(counts):
            sys.exit(f"{args.usd}: time {t} has {len(c.GetPointsAttr().Get(t))} points, expected {sum(counts)}")
    worst = 0.0
    if args.hair:
        hair_counts, hair_points = read_hair(args.hair)
        if hair_counts != counts:
            sys.exit(f"{args.usd}: curve vertex counts differ from {args.hair}")
        worst = max(max(abs(a - b) for a, b in zip(p, q)) for p, q in zip(points, hair_points))
        if worst > args.tolerance:
            sys.exit(f"{args.usd}: points differ from {args.hair} by {worst:.3g} (tolerance {args.tolerance})")
    print(f"usd-core {'.'.join(map(str, Usd.GetVersion()))}: {len(counts)} curves, {len(points)} points, "
          f"{len(samples)} time samples, largest difference from the cyHair export {worst:.3g}")


if __name__ == "__main__":
    main()
