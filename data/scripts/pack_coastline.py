#!/usr/bin/env python3
"""Packs a coastline text file (the `ring N` / `hole N` + `lon lat` format that
gen_coastline.js writes) into the compact binary `data/coastline/land-50m.bin`.

Usage: pack_coastline.py IN.txt OUT.bin

Format (read by `src/render/land.rs`, `parse_packed_rings`):
  - the 8 bytes `EDLACST1`;
  - an unsigned LEB128 varint: the number of rings;
  - per ring: a varint `2 n + hole` (n points; hole = 1 for an interior ring of the
    exterior ring before it), then n points, each two zigzag varints: the change of
    longitude, then of latitude, in hundredths of a degree, from the ring's previous point
    (the first point from 0, 0).
The text's coordinates have 2 decimals, so the packing is lossless.
"""
import sys

MAGIC = b"EDLACST1"


def varint(v, out):
    while v >= 0x80:
        out.append((v & 0x7F) | 0x80)
        v >>= 7
    out.append(v)


def zigzag(v):
    return (v << 1) ^ (v >> 63)


def main():
    rings, cur = [], None
    for line in open(sys.argv[1]):
        t = line.split()
        if not t or t[0].startswith("#"):
            continue
        if t[0] in ("ring", "hole"):
            cur = (t[0] == "hole", int(t[1]), [])
            rings.append(cur)
            continue
        cur[2].append((round(float(t[0]) * 100), round(float(t[1]) * 100)))
    out = bytearray(MAGIC)
    varint(len(rings), out)
    for hole, n, pts in rings:
        assert n == len(pts), "point count"
        varint(2 * n + int(hole), out)
        px = py = 0
        for x, y in pts:
            varint(zigzag(x - px), out)
            varint(zigzag(y - py), out)
            px, py = x, y
    open(sys.argv[2], "wb").write(out)
    print(f"{len(rings)} rings, {sum(len(r[2]) for r in rings)} points, {len(out)} bytes")


main()
