#!/usr/bin/env python3
"""check_png.py FILE W H [--state STATE.json] [--colors R,G,B:MIN[@PANEL] ...]: asserts a PNG
exists, has size W×H and is not blank (≥ 5 % of pixels differ from the most common colour,
≥ 8 distinct colours). Each --colors R,G,B:MIN also requires at least MIN pixels within ±40
per channel of that colour (e.g. the red of serial loci); with @PANEL only inside that panel's
rectangle as the app reported it in STATE.json ("panels"), and outside its legend ("widgets":
legend.PANEL), whose sample lines have the same colours. Standard library only (zlib)."""
import json, struct, sys, zlib
from collections import Counter


def read_png(path):
    data = open(path, 'rb').read()
    assert data[:8] == b'\x89PNG\r\n\x1a\n', 'not a PNG'
    pos, idat, w = 8, b'', None
    while pos < len(data):
        n, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b'IHDR':
            w, h, depth, ctype = struct.unpack('>IIBB', body[:10])
            assert depth == 8 and ctype in (2, 6), 'only 8-bit RGB/RGBA'
            bpp = 3 if ctype == 2 else 4
        elif kind == b'IDAT':
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    px = [tuple(r[i:i + 3]) for r in rows for i in range(0, stride, bpp)]
    return w, h, px


def main(argv):
    path, W, H = argv[1], int(argv[2]), int(argv[3])
    w, h, px = read_png(path)
    assert (w, h) == (W, H), f'{path}: size {w}x{h}, expected {W}x{H}'
    counts = Counter(px)
    bg, nbg = counts.most_common(1)[0]
    frac = 1 - nbg / len(px)
    assert frac >= 0.05, f'{path}: blank ({frac:.1%} non-background pixels)'
    assert len(counts) >= 8, f'{path}: only {len(counts)} colours'
    args = argv[4:]
    panels, widgets = {}, {}
    for k in range(0, len(args), 2):
        if args[k] == '--state':
            state = json.load(open(args[k + 1]))
            panels, widgets = state['panels'], state.get('widgets', {})
            continue
        assert args[k] == '--colors'
        spec, _, panel = args[k + 1].partition('@')
        rgb, mn = spec.split(':')
        r, g, b = map(int, rgb.split(','))
        if panel:
            x0, y0, x1, y1 = (int(v) for v in panels[panel])
            lx0, ly0, lx1, ly1 = (int(v) for v in widgets.get('legend.' + panel, (0, 0, 0, 0)))
            region = Counter(px[y * w + x] for y in range(max(0, y0), min(h, y1))
                             for x in range(max(0, x0), min(w, x1))
                             if not (lx0 <= x < lx1 and ly0 <= y < ly1))
        else:
            region = counts
        n = sum(c for (pr, pg, pb), c in region.items()
                if abs(pr - r) <= 40 and abs(pg - g) <= 40 and abs(pb - b) <= 40)
        where = f' in the {panel} panel' if panel else ''
        assert n >= int(mn), f'{path}: {n} pixels near ({r},{g},{b}){where}, expected ≥ {mn}'
    print(f'{path}: {w}x{h}, {frac:.1%} non-background, {len(counts)} colours')


if __name__ == '__main__':
    try:
        main(sys.argv)
    except AssertionError as e:
        print(f'check_png: FAIL: {e}', file=sys.stderr)
        sys.exit(1)
