#!/usr/bin/env python3
"""make_icons.py OUTDIR: writes icon-192.png and icon-512.png (the web manifest's install icons),
drawn from the same shapes as web/icon.svg (64-unit canvas) with antialiased coverage.
Python 3 standard library only (zlib PNG writer); nothing binary is committed."""
import math
import os
import struct
import sys
import zlib

BG = (0x1a, 0x1a, 0x1f)
LINK = (0xe6, 0xe6, 0xea)
BASE = (0x8c, 0x8c, 0x96)
JOINT = (0xfa, 0xc8, 0x3c)
ELLIPSE = (0xb0, 0x6c, 0xff)
CHAIN = [(12, 46), (22, 28), (32, 14), (42, 28), (52, 46)]
JOINTS = [((32, 14), 4.5), ((22, 28), 3.5), ((42, 28), 3.5), ((12, 46), 3.5), ((52, 46), 3.5)]


def seg_dist(px, py, a, b):
    ax, ay = a
    bx, by = b
    dx, dy = bx - ax, by - ay
    t = max(0.0, min(1.0, ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)))
    return math.hypot(px - ax - t * dx, py - ay - t * dy)


def render(size):
    s = size / 64.0          # px per unit
    px_unit = 1.0 / s        # one pixel in units: the antialiasing ramp
    rgba = bytearray(size * size * 4)

    def blend(x, y, color, cov):
        if cov <= 0.0:
            return
        i = (y * size + x) * 4
        a0 = rgba[i + 3] / 255.0
        a = cov + a0 * (1.0 - cov)
        for k in range(3):
            c0 = rgba[i + k] / 255.0 * a0
            c = (color[k] / 255.0 * cov + c0 * (1.0 - cov)) / a if a > 0 else 0.0
            rgba[i + k] = int(round(255 * c))
        rgba[i + 3] = int(round(255 * a))

    def shape(box, coverage, color):
        x0, y0, x1, y1 = (max(0, int(box[0] * s) - 1), max(0, int(box[1] * s) - 1),
                          min(size, int(box[2] * s) + 2), min(size, int(box[3] * s) + 2))
        for y in range(y0, y1):
            uy = (y + 0.5) / s
            for x in range(x0, x1):
                blend(x, y, color, coverage((x + 0.5) / s, uy))

    def ramp(signed):  # signed distance in units (negative inside) → coverage
        return max(0.0, min(1.0, 0.5 - signed / px_unit))

    def rounded_rect(ux, uy, r=12.0):
        qx, qy = abs(ux - 32) - (32 - r), abs(uy - 32) - (32 - r)
        outside = math.hypot(max(qx, 0.0), max(qy, 0.0)) + min(max(qx, qy), 0.0) - r
        return ramp(outside)

    shape((0, 0, 64, 64), rounded_rect, BG)
    for a, b in zip(CHAIN, CHAIN[1:]):
        shape((min(a[0], b[0]) - 3, min(a[1], b[1]) - 3, max(a[0], b[0]) + 3, max(a[1], b[1]) + 3),
              lambda ux, uy, a=a, b=b: ramp(seg_dist(ux, uy, a, b) - 2.0), LINK)
    shape((9, 43, 55, 49), lambda ux, uy: ramp(seg_dist(ux, uy, (12, 46), (52, 46)) - 2.0), BASE)
    for (cx, cy), r in JOINTS:
        shape((cx - r - 1, cy - r - 1, cx + r + 1, cy + r + 1),
              lambda ux, uy, cx=cx, cy=cy, r=r: ramp(math.hypot(ux - cx, uy - cy) - r), JOINT)

    def ellipse_ring(ux, uy, cx=32.0, cy=14.0, rx=9.0, ry=4.0, w=0.9):
        dx, dy = (ux - cx) / rx, (uy - cy) / ry
        k = math.hypot(dx, dy)
        if k == 0.0:
            return 0.0
        grad = math.hypot(dx / rx, dy / ry) / k  # |∇k|, so (k − 1)/|∇k| ≈ distance in units
        return ramp(abs(k - 1.0) / grad - w)

    shape((21, 8, 43, 20), ellipse_ring, ELLIPSE)
    return bytes(rgba)


def write_png(path, size, rgba):
    raw = b''.join(b'\x00' + rgba[y * size * 4:(y + 1) * size * 4] for y in range(size))

    def chunk(kind, body):
        return struct.pack('>I', len(body)) + kind + body + struct.pack('>I', zlib.crc32(kind + body) & 0xffffffff)

    png = (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', size, size, 8, 6, 0, 0, 0)) +
           chunk(b'IDAT', zlib.compress(raw, 9)) + chunk(b'IEND', b''))
    tmp = path + '.tmp'
    with open(tmp, 'wb') as f:
        f.write(png)
    os.replace(tmp, path)


def main():
    if len(sys.argv) != 2:
        sys.exit('usage: make_icons.py OUTDIR')
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    for size in (192, 512):
        write_png(os.path.join(out, 'icon-%d.png' % size), size, render(size))


if __name__ == '__main__':
    main()
