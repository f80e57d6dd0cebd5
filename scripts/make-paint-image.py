#!/usr/bin/env python3
"""Writes assets/paint/parkfx.png, the paint simulation's default image:
white letters "parkfx" on black (white = paint), 512 x 208, 8-bit grey.

Uses the standard library only (a 5 x 9 cell font, scaled up with rounded
corners, anti-aliased by supersampling). Run from the repository root:
    python3 scripts/make-paint-image.py
"""

import struct
import sys
import zlib
from pathlib import Path

WIDTH, HEIGHT = 512, 208
SUPER = 4  # supersampling per axis

# 5 x 9 cells: rows 0-1 ascenders, 2-6 the x-height, 7-8 descenders.
GLYPHS = {
    "p": [".....", ".....", "####.", "#...#", "#...#", "#...#", "####.", "#....", "#...."],
    "a": [".....", ".....", ".###.", "....#", ".####", "#...#", ".####", ".....", "....."],
    "r": [".....", ".....", "#.##.", "##..#", "#....", "#....", "#....", ".....", "....."],
    "k": ["#....", "#....", "#..#.", "#.#..", "##...", "#.#..", "#..#.", ".....", "....."],
    "f": ["..##.", ".#...", "####.", ".#...", ".#...", ".#...", ".#...", ".....", "....."],
    "x": [".....", ".....", "#...#", ".#.#.", "..#..", ".#.#.", "#...#", ".....", "....."],
}


def coverage(text, cell, origin_x, origin_y, radius):
    """Per supersample: 1 inside a glyph's (rounded) cells, else 0."""
    w, h = WIDTH * SUPER, HEIGHT * SUPER
    rows = [bytearray(w) for _ in range(h)]
    c = cell * SUPER
    r = radius * SUPER
    x0 = origin_x * SUPER
    for ch in text:
        glyph = GLYPHS[ch]
        for gy, line in enumerate(glyph):
            for gx, mark in enumerate(line):
                if mark != "#":
                    continue
                left = x0 + gx * c
                top = origin_y * SUPER + gy * c
                # A neighbour on a side means that side's corners stay square.
                def filled(dx, dy):
                    yy, xx = gy + dy, gx + dx
                    return 0 <= yy < len(glyph) and 0 <= xx < len(line) and glyph[yy][xx] == "#"
                for y in range(int(top), int(top + c)):
                    for x in range(int(left), int(left + c)):
                        fx, fy = x - left, y - top
                        cx = r if fx < r else (c - r if fx > c - r else fx)
                        cy = r if fy < r else (c - r if fy > c - r else fy)
                        corner_x = -1 if fx < r else (1 if fx > c - r else 0)
                        corner_y = -1 if fy < r else (1 if fy > c - r else 0)
                        if corner_x and corner_y and not (
                            filled(corner_x, 0) or filled(0, corner_y) or filled(corner_x, corner_y)
                        ):
                            if (fx - cx) ** 2 + (fy - cy) ** 2 > r * r:
                                continue
                        rows[y][x] = 1
        x0 += (len(glyph[0]) + 1) * c
    return rows


def downsample(rows):
    out = []
    for y in range(HEIGHT):
        line = bytearray(WIDTH)
        for x in range(WIDTH):
            total = 0
            for sy in range(SUPER):
                row = rows[y * SUPER + sy]
                total += sum(row[x * SUPER:(x + 1) * SUPER])
            line[x] = round(255 * total / (SUPER * SUPER))
        out.append(line)
    return out


def png(rows):
    raw = b"".join(b"\x00" + bytes(r) for r in rows)

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    header = struct.pack(">IIBBBBB", WIDTH, HEIGHT, 8, 0, 0, 0, 0)  # 8-bit greyscale
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
            chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def main():
    text = "parkfx"
    cell = 13  # pixels per font cell
    columns = sum(len(GLYPHS[c][0]) + 1 for c in text) - 1
    origin_x = (WIDTH - columns * cell) // 2
    origin_y = (HEIGHT - 9 * cell) // 2 - 24  # a little high: room for the paint to run
    rows = downsample(coverage(text, cell, origin_x, origin_y, radius=4))
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path("assets/paint/parkfx.png")
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_bytes(png(rows))
    print(out)


if __name__ == "__main__":
    main()
