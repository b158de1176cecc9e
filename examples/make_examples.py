#!/usr/bin/env python3
"""Writes the generated examples beside this script (output committed): icosphere.obj, box_textured.gltf and box_tinted.gltf.
cube.obj is hand-written. All CC0-1.0 (made for flowfold). Deterministic."""
import base64
import json
import math
import os
import struct
import sys
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tests", "data"))
import make_test_data as t  # noqa: E402  (the glTF builder and the cube)


def icosphere(subdivisions, radius):
    p = (1 + math.sqrt(5)) / 2
    v = [(-1, p, 0), (1, p, 0), (-1, -p, 0), (1, -p, 0), (0, -1, p), (0, 1, p), (0, -1, -p), (0, 1, -p),
         (p, 0, -1), (p, 0, 1), (-p, 0, -1), (-p, 0, 1)]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6),
         (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10),
         (8, 6, 7), (9, 8, 1)]
    v = [tuple(c / math.sqrt(sum(x * x for x in q)) for c in q) for q in v]
    for _ in range(subdivisions):
        mid = {}
        def m(a, b):
            k = (min(a, b), max(a, b))
            if k not in mid:
                c = [(v[a][i] + v[b][i]) / 2 for i in range(3)]
                n = math.sqrt(sum(x * x for x in c))
                v.append(tuple(x / n for x in c))
                mid[k] = len(v) - 1
            return mid[k]
        nf = []
        for a, b, c in f:
            ab, bc, ca = m(a, b), m(b, c), m(c, a)
            nf += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        f = nf
    return [tuple(radius * x for x in q) for q in v], f


def checker_png(n=8):
    rows = b""
    for y in range(n):
        rows += b"\0" + b"".join((b"\xff\x80\x20" if (x + y) % 2 else b"\x20\x60\xff") for x in range(n))
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", n, n, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b""))


def main():
    v, f = icosphere(2, 30.0)
    with open(os.path.join(HERE, "icosphere.obj"), "w") as out:
        out.write("# flowfold example: icosphere, 2 subdivisions, radius 30 mm, 320 triangles (CC0-1.0)\n")
        out.write("".join("v %.6f %.6f %.6f\n" % q for q in v))
        out.write("".join("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in f))
    g = t.cube_gltf_split()
    png = checker_png()
    g.j["images"] = [{"uri": "data:image/png;base64," + base64.b64encode(png).decode()}]
    g.j["textures"] = [{"source": 0}]
    g.j["materials"] = [{"name": "checker", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
    g.j["asset"]["generator"] = "flowfold examples/make_examples.py"
    # The cube of make_test_data is 20 mm; scale it to 40 mm by a node transform.
    g.j["nodes"] = [{"mesh": 0, "scale": [2, 2, 2]}]
    with open(os.path.join(HERE, "box_textured.gltf"), "w") as out:
        out.write(g.gltf())
    # The same box tinted: glTF's base colour is texture x baseColorFactor (linear light).
    g.j["materials"] = [{"name": "tinted checker", "pbrMetallicRoughness": {
        "baseColorTexture": {"index": 0}, "baseColorFactor": [1.0, 0.5, 0.2, 1.0]}}]
    with open(os.path.join(HERE, "box_tinted.gltf"), "w") as out:
        out.write(g.gltf())


if __name__ == "__main__":
    main()
