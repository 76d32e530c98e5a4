#!/usr/bin/env python3
"""Compares two RGBA8 PNG screenshots written by hairsketch: counts the pixels that differ inside
and outside a box. Usage: png_check.py A.png B.png X0 Y0 X1 Y1 -> prints "inside N outside M"."""
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit(f"{path}: not a PNG")
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            if depth != 8 or colour != 6:
                raise SystemExit(f"{path}: expected 8-bit RGBA")
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * 4
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 4] if i >= 4 else 0
            b = prev[i]
            c = prev[i - 4] if i >= 4 else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, rows


def main():
    (wa, ha, a), (wb, hb, b) = read_png(sys.argv[1]), read_png(sys.argv[2])
    if (wa, ha) != (wb, hb):
        raise SystemExit("different sizes")
    x0, y0, x1, y1 = map(int, sys.argv[3:7])
    inside = outside = 0
    for y in range(ha):
        ra, rb = a[y], b[y]
        for x in range(wa):
            pa, pb = ra[4 * x:4 * x + 3], rb[4 * x:4 * x + 3]
            if max(abs(pa[k] - pb[k]) for k in range(3)) > 24:
                if x0 <= x <= x1 and y0 <= y <= y1:
                    inside += 1
                else:
                    outside += 1
    print(f"inside {inside} outside {outside}")


if __name__ == "__main__":
    main()
