#!/usr/bin/env python3
"""Compares two cyHair files strand by strand, whatever their strand order: every strand of the
first must have a strand of the same point count in the second whose points all lie within the
tolerance (after multiplying the first file's points by --scale and turning --up to +y, --front to +z). Prints the largest difference;
exits 1 when a strand has no match. With --skip-roots, the first point of each strand is left out
of the comparison (roots moved onto the head on import) and its largest move is printed apart."""
import argparse
import struct
import sys


def read_hair(path):
    data = open(path, "rb").read()
    if data[:4] != b"HAIR":
        sys.exit(f"{path}: byte 0: expected the magic HAIR")
    count, points, arrays, default_segments = struct.unpack_from("<IIII", data, 4)
    offset = 128
    if arrays & 1:
        segments = struct.unpack_from(f"<{count}H", data, offset)
        offset += 2 * count
    else:
        segments = [default_segments] * count
    xyz = struct.unpack_from(f"<{3 * points}f", data, offset)
    strands, i = [], 0
    for s in segments:
        strands.append([xyz[3 * k:3 * k + 3] for k in range(i, i + s + 1)])
        i += s + 1
    return strands


def axis(text):
    sign = -1.0 if text.startswith("-") else 1.0
    return tuple(sign if c == text.lstrip("+-") else 0.0 for c in "xyz")


def default_front(up):
    """compute/geometry/UpAxis.h: +z for y or x up (negated with -y), -y for z up (+y for -z)."""
    if up[1]:
        return (0.0, 0.0, up[1])
    if up[2]:
        return (0.0, -up[2], 0.0)
    return (0.0, 0.0, 1.0)


def to_scene_axes(p, up, front):
    """The rotation hairsketch import applies: up to +y, front to +z, up x front to +x."""
    right = (up[1] * front[2] - up[2] * front[1], up[2] * front[0] - up[0] * front[2],
             up[0] * front[1] - up[1] * front[0])
    return tuple(sum(a * b for a, b in zip(v, p)) for v in (right, up, front))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("original")
    parser.add_argument("exported")
    parser.add_argument("--scale", type=float, default=1.0)
    parser.add_argument("--up", default="y")
    parser.add_argument("--front", help="default: as hairsketch import assumes for --up")
    parser.add_argument("--tolerance", type=float, required=True)
    parser.add_argument("--skip-roots", action="store_true")
    args = parser.parse_args()
    up = axis(args.up)
    front = axis(args.front) if args.front else default_front(up)
    original = [[to_scene_axes(tuple(c * args.scale for c in p), up, front) for p in s]
                for s in read_hair(args.original)]
    exported = read_hair(args.exported)
    if len(original) != len(exported):
        sys.exit(f"strand counts differ: {len(original)} in {args.original}, {len(exported)} in {args.exported}")
    by_root = {}
    for e in exported:
        by_root.setdefault(len(e), []).append(e)
    first = 1 if args.skip_roots else 0
    worst, worst_root = 0.0, 0.0
    for index, s in enumerate(original):
        best = None
        for e in by_root.get(len(s), []):
            d = max(max(abs(a - b) for a, b in zip(p, q)) for p, q in zip(s[first:], e[first:]))
            if best is None or d < best[0]:
                best = (d, e)
        if best is None or best[0] > args.tolerance:
            sys.exit(f"strand {index} ({len(s)} points): no exported strand within {args.tolerance}"
                     + ("" if best is None else f" (nearest differs by {best[0]:.3g})"))
        worst = max(worst, best[0])
        worst_root = max(worst_root, max(abs(a - b) for a, b in zip(s[0], best[1][0])))
    print(f"{len(original)} strands match: largest point difference {worst:.3g}"
          + (f", largest root move {worst_root:.3g}" if args.skip_roots else ""))


if __name__ == "__main__":
    main()
