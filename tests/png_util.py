#!/usr/bin/env python3
"""PNG reading for the shell and browser tests, in pure Python (no Pillow on a fresh machine).

Decodes the 8-bit RGB and RGBA PNGs that hymesh, the viewer and headless Chromium write (all five
row filters). Used as a module (`read_png`, `pixel_at`) and from shell tests as a command:
  png_util.py info FILE     -> "W H"
  png_util.py stats FILE    -> "W H distinct-colours reddish-pixels"
  png_util.py diff A B      -> fraction of pixels differing by more than 8 in a channel (1.0 if sizes differ)
  png_util.py ink FILE      -> number of pixels that differ from the top-left (background) pixel
"""
import struct
import sys
import zlib

SIGNATURE = b'\x89PNG\r\n\x1a\n'


def read_png(source):
    """source: a path or the PNG's bytes. Returns (width, height, bytes_per_pixel, pixel_bytes)."""
    data = source if isinstance(source, (bytes, bytearray)) else open(source, 'rb').read()
    if data[:8] != SIGNATURE:
        raise ValueError(f'{source if isinstance(source, str) else "data"}: not a PNG')
    pos, idat, w, h, ctype = 8, b'', 0, 0, None
    while pos < len(data):
        n, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b'IHDR':
            w, h, depth, ctype = struct.unpack('>IIBB', body[:10])
            if depth != 8 or ctype not in (2, 6):
                raise ValueError(f'unsupported PNG: bit depth {depth}, colour type {ctype}')
        elif kind == b'IDAT':
            idat += body
        pos += 12 + n
    bpp = 4 if ctype == 6 else 3
    raw, stride = zlib.decompress(idat), w * bpp
    rows, prev, i = [], bytearray(stride), 0
    for _ in range(h):
        f = raw[i]
        line = bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return w, h, bpp, b''.join(rows)


def pixel_at(image, x, y):
    """The (r, g, b) of pixel (x, y), y down, of an image from read_png."""
    w, _, bpp, px = image
    i = (y * w + x) * bpp
    return tuple(px[i:i + 3])


def differing_fraction(a, b, tolerance=8):
    (w1, h1, b1, p1), (w2, h2, b2, p2) = a, b
    if (w1, h1) != (w2, h2):
        return 1.0
    bad = sum(1 for i in range(w1 * h1)
              if max(abs(p1[i * b1 + k] - p2[i * b2 + k]) for k in range(3)) > tolerance)
    return bad / (w1 * h1)


def main(argv):
    cmd = argv[1]
    if cmd == 'info':
        with open(argv[2], 'rb') as f:
            print(*struct.unpack('>II', f.read(24)[16:24]))
    elif cmd == 'stats':
        w, h, bpp, px = read_png(argv[2])
        colours, red = set(), 0
        for i in range(0, len(px), bpp):
            r, g, b = px[i], px[i + 1], px[i + 2]
            colours.add((r, g, b))
            red += r > g + 40 and r > b + 40
        print(w, h, len(colours), red)
    elif cmd == 'diff':
        print(differing_fraction(read_png(argv[2]), read_png(argv[3])))
    elif cmd == 'ink':
        w, h, bpp, px = read_png(argv[2])
        background = px[0:3]
        print(sum(1 for i in range(0, len(px), bpp) if px[i:i + 3] != background))
    else:
        sys.exit(f'png_util.py: unknown command "{cmd}" (info, stats, diff, ink)')


if __name__ == '__main__':
    main(sys.argv)
