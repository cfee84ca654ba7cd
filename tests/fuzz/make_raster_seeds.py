#!/usr/bin/env python3
"""Writes the raster target's seed inputs (tests/fuzz/corpus/raster/).

The byte layout is the one targets/raster.cpp reads with FuzzInput, in the same order; rerun
this script (and commit the result) whenever that order changes. Numbers use FuzzInput's
"ordinary" encoding: a kind byte 2, then int16 = value * 4096 / scale, little-endian.
"""
import os
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


class W:
    def __init__(self):
        self.b = bytearray()

    def u8(self, v):
        self.b += bytes([v & 0xFF])

    def u16(self, v):
        self.b += struct.pack("<H", v & 0xFFFF)

    def u32(self, v):
        self.b += struct.pack("<I", v & 0xFFFFFFFF)

    def flag(self, v):
        self.u8(1 if v else 0)

    def range(self, lo, hi, v):  # FuzzInput::range: lo + u32 % (hi - lo + 1)
        self.u32(v - lo)

    def num(self, value, scale):
        self.u8(2)
        self.u16(int(round(value * 4096 / scale)) & 0xFFFF)

    def special(self, index):  # FuzzInput::number kind 1: the special-values table
        self.u8(1)
        self.u8(index)

    def num3(self, v, scale):
        for c in v:
            self.num(c, scale)


CUBE_V = [(-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1), (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)]
CUBE_T = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4),
          (3, 6, 2), (3, 7, 6), (0, 4, 7), (0, 7, 3), (1, 2, 6), (1, 6, 5)]


def scene(w=32, h=32, fmt=0, dither=False, affine=False, band=1, max_band=1, active=48,
          verts=CUBE_V, tris=CUBE_T, extent=1.0, size=0.5, normals=True, objects=((0, 2, True, -3.0),),
          lights=1, local=False, n=32, table=True, nan_vertex=False, view_z=None):
    o = W()
    o.range(1, 48, w)
    o.range(1, 48, h)
    o.u8(0)  # odd: ordinary
    o.u8(fmt)
    o.flag(dither)
    o.flag(affine)
    o.range(0, 4, band)
    o.range(1, 4, max_band)
    o.range(0, 300, active)
    o.u8(0)
    o.range(0, 40, len(verts))
    o.range(0, 80, len(tris))
    o.flag(extent == 8.0)
    for i, v in enumerate(verts):
        if nan_vertex and i == 0:
            o.special(0)
            o.special(1)
            o.special(3)
        else:
            o.num3([c * size for c in v], extent)
    o.flag(normals)
    if normals:
        for v in verts:
            l = sum(c * c for c in v) ** 0.5 or 1
            o.num3([0.99 * c / l for c in v], 0.7)
    o.flag(False)  # small indices
    for t in tris:
        for i in t:
            o.u8(i)
    for m in range(2):
        o.num3([0.1, 0.05, 0.02], 1)
        o.num3([0.7, 0.35, 0.14], 1)
        o.num3([0.5, 0.5, 0.5], 1)
        o.num3([0, 0, 0], 1)
        o.flag(False)
        o.range(1 << 16, 2000 << 16, n << 16)
        o.flag(m == 1)
        o.flag(table)
    o.range(1, 3, len(objects))
    for mat, shading, cull, z in objects:
        o.u8(mat)
        o.u8(shading)
        o.flag(cull)
        o.flag(False)
        o.num(z, 4)
    o.flag(False)  # standard view
    o.flag(False)
    o.flag(view_z is not None)
    if view_z is not None:
        o.num(view_z, 0.5)
    o.flag(False)
    o.num3([0.1, 0.1, 0.1], 0.2)
    o.flag(local)
    o.u8(lights)
    for i in range(8):
        o.u8(i % 3)
        o.num3([1, 1, 1], 1)
        d = [0.57735, 0.57735, 0.57735]
        o.num3(d, 1)
        o.num3([1.0, 2.0, 2.0], 4)
        o.num(1, 1)
        o.num(0, 1)
        o.num(0.05, 1)
        o.num(0.8, 1)
        o.u32(4 << 16)
    return bytes(o.b)


def main():
    out = os.path.join(HERE, "corpus", "raster")
    os.makedirs(out, exist_ok=True)
    seeds = {
        "cube-phong-rgb565.bin": scene(),
        "cube-gouraud-grey4-dither.bin": scene(fmt=7, dither=True, objects=((0, 1, True, -3.0),)),
        "cube-flat-mono1-band3.bin": scene(fmt=8, band=3, max_band=4, objects=((1, 0, False, -3.0),)),
        "three-objects-8-lights-local.bin": scene(fmt=5, lights=8, local=True,
                                                  objects=((0, 2, True, -3.0), (1, 1, False, -2.5), (0, 0, True, -4.0))),
        "near-crossing.bin": scene(objects=((0, 2, False, 2.7),), view_z=0.1),
        "nan-vertex.bin": scene(nan_vertex=True),
        "huge-extent-affine.bin": scene(extent=8.0, size=7.9, affine=True, fmt=6),
        "one-active-slot.bin": scene(active=1, fmt=4),
        "wide-line.bin": scene(w=48, h=1, fmt=1),
    }
    for name, data in seeds.items():
        with open(os.path.join(out, name), "wb") as f:
            f.write(data)
    print(f"wrote {len(seeds)} seeds to {out}", file=sys.stderr)


if __name__ == "__main__":
    main()
