#!/usr/bin/env python3
"""Writes the hostile-input corpus of issue 19 into OUT_DIR (default: a folder beside this script is never
used; the suite passes a scratch folder) together with OUT_DIR/cases.json: one case per line, each
{"name", "args" (flowfold's arguments, "{dir}" standing for OUT_DIR), "exit" (the code expected),
"mentions" (a piece of the one stderr line), "mb" (address-space limit), "seconds" (time limit)}.
tests/cli/test_hostile.cpp runs every case under those limits. Nothing here is committed as data: the
files are made on each run, deterministically. CC0-1.0.
"""
import base64
import json
import os
import struct
import sys
import zlib

CASES = []


def case(name, args, exit_code, mentions, mb=1024, seconds=30, names_file=True, needs_limit=False):
    """names_file: the error line names one of the case's paths (False for option errors, which have none);
    needs_limit: the outcome comes from the address-space limit itself (skipped under AddressSanitizer)."""
    CASES.append({"name": name, "args": args, "exit": exit_code, "mentions": mentions, "mb": mb,
                  "seconds": seconds, "names_file": names_file, "needs_limit": needs_limit})


def write(out, name, data):
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(out, name), "wb") as f:
        f.write(data)
    return "{dir}/" + name


def b64(data):
    return "data:application/octet-stream;base64," + base64.b64encode(data).decode()


def triangle_gltf(extra=None, materials=None, images=None, textures=None, nodes=None, accessors=None):
    """A one-triangle glTF (embedded buffer) to which hostile parts are added."""
    pos = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    uv = struct.pack("<6f", 0, 0, 1, 0, 0, 1)
    g = {"asset": {"version": "2.0"},
         "buffers": [{"byteLength": len(pos + uv), "uri": b64(pos + uv)}],
         "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 24}],
         "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                        "min": [0, 0, 0], "max": [1, 1, 0]},
                       {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"}],
         "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}}]}],
         "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0}
    if materials is not None:
        g["materials"] = materials
        g["meshes"][0]["primitives"][0]["material"] = 0
    if images is not None:
        g["images"] = images
    if textures is not None:
        g["textures"] = textures
    if nodes is not None:
        g["nodes"] = nodes
        g["scenes"] = [{"nodes": list(range(len(nodes)))}]
    if accessors is not None:
        g["accessors"] += accessors
    if extra:
        g.update(extra)
    return g


def png(width, height):
    """A grey RGB PNG, compressed well (rows of one value)."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    raw = (b"\x00" + b"\x80" * (3 * width)) * height
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def tetrahedra_obj(count):
    lines = []
    for i in range(count):
        x, y = (i % 200) * 3.0, (i // 200) * 3.0
        for p in ((x, y, 0), (x + 1, y, 0), (x, y + 1, 0), (x, y, 1)):
            lines.append("v %g %g %g" % p)
        b = 4 * i
        for f in ((1, 3, 2), (1, 2, 4), (2, 3, 4), (3, 1, 4)):
            lines.append("f %d %d %d" % tuple(b + k for k in f))
    return "\n".join(lines) + "\n"


CUBE_OBJ = """v -1 -1 -1
v 1 -1 -1
v 1 1 -1
v -1 1 -1
v -1 -1 1
v 1 -1 1
v 1 1 1
v -1 1 1
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 2 3 7 6
f 3 4 8 7
f 4 1 5 8
"""


def scaled_cube(k):
    out = []
    for line in CUBE_OBJ.splitlines():
        t = line.split()
        out.append("v %r %r %r" % tuple(float(c) * k for c in t[1:]) if t[0] == "v" else line)
    return "\n".join(out) + "\n"


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "."
    os.makedirs(out, exist_ok=True)

    # 1. Crashes: an image's bufferView past its buffer (tinygltf copies it unchecked), by a lot and a little.
    for name, length in (("gltf_image_view_overrun.gltf", 1 << 20), ("gltf_image_view_overrun_small.gltf", 5)):
        g = {"asset": {"version": "2.0"},
             "buffers": [{"byteLength": 4, "uri": "data:application/octet-stream;base64,AAAAAA=="}],
             "bufferViews": [{"buffer": 0, "byteLength": length}],
             "images": [{"bufferView": 0, "mimeType": "image/png"}]}
        case(name, ["info", write(out, name, json.dumps(g))], 3, "lies outside buffer 0")
    # JSON nested deep enough to overflow a recursive parser's stack, in every place a value may sit.
    for depth in (2000, 50000):
        deep = "[" * depth + "]" * depth
        for where, text in (("extras", '{"asset":{"version":"2.0","extras":%s}}' % deep),
                            ("version", '{"asset":{"version":%s}}' % deep),
                            ("extensions", '{"asset":{"version":"2.0"},"extensions":{"x":%s}}' %
                             ("{\"a\":" * depth + "1" + "}" * depth))):
            name = "json_deep_%s_%d.gltf" % (where, depth)
            case(name, ["info", write(out, name, text)], 3, "nested deeper than")
    # GLB with the same deep JSON chunk.
    deep = ('{"asset":{"version":"2.0","extras":%s}}' % ("[" * 30000 + "]" * 30000)).encode()
    deep += b" " * (-len(deep) % 4)
    glb = b"glTF" + struct.pack("<II", 2, 20 + len(deep)) + struct.pack("<I", len(deep)) + b"JSON" + deep
    case("json_deep.glb", ["info", write(out, "json_deep.glb", glb)], 3, "nested deeper than")
    # A deep but legal value whose refusal must not quote it whole.
    name = "gltf_version_long.gltf"
    case(name, ["info", write(out, name, '{"asset":{"version":"%s"}}' % ("9" * 100000))], 3, "is not supported")

    # 2. Hangs: a PLY element without properties claims 2^63-1 items (62 bytes).
    name = "ply_propertyless_element.ply"
    case(name, ["info", write(out, name, "ply\nformat ascii 1.0\nelement a 9223372036854775807\nend_header\n")],
         3, "without a vertex element", seconds=10)
    name = "ply_propertyless_then_vertex.ply"
    case(name, ["info", write(out, name, "ply\nformat ascii 1.0\nelement a 9223372036854775807\n"
                              "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                              "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                              "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")], 0, "", seconds=10)

    # 3. Memory and time bombs.
    # Sparse accessors without a bufferView (4M zero vertices each), instanced by many nodes.
    sparse = {"componentType": 5126, "count": 4000000, "type": "VEC3",
              "sparse": {"count": 1, "indices": {"bufferView": 0, "componentType": 5125},
                         "values": {"bufferView": 0}}}
    g = triangle_gltf(accessors=[sparse], nodes=[{"mesh": 1}] * 64)
    g["meshes"].append({"primitives": [{"attributes": {"POSITION": 2}}]})
    name = "gltf_sparse_instanced.gltf"
    case(name, ["info", write(out, name, json.dumps(g))], 3, "without a bufferView claims", mb=1024)
    # The same under an address space too small for what the ceilings allow: the allocation that fails is
    # still the file's, said with its name (exit 3), never "internal error" or a bare "out of memory".
    case("gltf_sparse_instanced_160mb", ["info", "{dir}/" + name], 3, "out of memory reading it as glTF", mb=160,
         needs_limit=True)
    # A glTF listing itself as an image thousands of times (each a material's texture), and as a buffer.
    name = "gltf_self_images.gltf"
    n = 4000
    g = triangle_gltf(materials=[{"pbrMetallicRoughness": {"baseColorTexture": {"index": i}}} for i in range(n)],
                      images=[{"uri": name} for _ in range(n)], textures=[{"source": i} for i in range(n)])
    g["asset"]["extras"] = "x" * 200000
    case(name, ["info", write(out, name, json.dumps(g))], 0, "", mb=1024)
    name = "gltf_self_buffers.gltf"
    g = triangle_gltf()
    g["asset"]["extras"] = "x" * 200000
    g["buffers"] += [{"byteLength": 1000, "uri": name} for _ in range(2000)]
    case(name, ["info", write(out, name, json.dumps(g))], 3, "buffers claim", mb=1024)
    # One embedded 8192² PNG shared by 30 materials with different base colour factors; the triangle uses one.
    image = png(8192, 8192)
    g = triangle_gltf(materials=[{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
                                                           "baseColorFactor": [1 - i / 40, 1, 1, 1]}}
                                 for i in range(30)],
                      images=[{"uri": "data:image/png;base64," + base64.b64encode(image).decode()}],
                      textures=[{"source": 0}])
    name = "gltf_big_png_30_materials.gltf"
    write(out, name, json.dumps(g))
    case(name, ["{dir}/" + name, "--quiet", "-o", "{dir}/big_png.pdf"], 0, "", mb=2048, seconds=60)
    # A 4096² PNG, with every one of 30 materials on a face of its own: decoded once, tinted until the
    # 256 Mpixel texture ceiling, the rest painted in their base colour (one warning).
    g["images"] = [{"uri": "data:image/png;base64," + base64.b64encode(png(4096, 4096)).decode()}]
    g["meshes"] = [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "material": i}]}
                   for i in range(30)]
    g["nodes"] = [{"mesh": i, "translation": [2.0 * i, 0, 0]} for i in range(30)]
    g["scenes"] = [{"nodes": list(range(30))}]
    name = "gltf_big_png_30_materials_used.gltf"
    write(out, name, json.dumps(g))
    case(name, ["{dir}/" + name, "--quiet", "-o", "{dir}/big_png_used.png", "--dpi", "20"], 0, "", mb=2048, seconds=90)
    # An OBJ whose mtllib names itself many times.
    name = "obj_mtllib_self.obj"
    write(out, name, ("mtllib" + (" " + name) * 20000 + "\n") * 4 + CUBE_OBJ)
    case(name, ["info", "{dir}/" + name], 0, "", seconds=10)

    # Per-piece work sized to the piece: 32 000 separate tetrahedra (4 MB) took 168 s, all pieces' roots
    # sharing the overlap index's cells at the origin.
    name = "obj_tetrahedra_32000.obj"
    write(out, name, tetrahedra_obj(32000))
    case(name, ["{dir}/" + name, "--quiet", "--net-json", "{dir}/tets.json"], 0, "", mb=2048, seconds=90)
    # A small model at an absurd scale: tens of thousands of tiled pages, then out of memory.
    write(out, "small_cube.obj", CUBE_OBJ)
    for scale in ("3000", "1e7"):
        case("scale_%s_pages" % scale, ["{dir}/small_cube.obj", "--quiet", "--scale", scale, "-o", "{dir}/big.pdf"],
             2, "more than the 2000 pages", names_file=False)

    # 6. Late and wrong answers that are about files.
    name = "off_count_overflow.off"
    case(name, ["info", write(out, name, "OFF\n3074457345618258603 1 0\n0 0 0\n")], 3, "larger than the file")
    for name, text in (("obj_bom.obj", "\ufeff" + CUBE_OBJ),
                       ("stl_ascii_bom.stl", "\ufeffsolid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"
                        "vertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n"),
                       ("ply_bom.ply", "\ufeffply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                        "property float y\nproperty float z\nelement face 1\n"
                        "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")):
        case(name, ["info", write(out, name, text)], 0, "")
    g = triangle_gltf(extra={"extensionsUsed": ["EXT_nobody_knows"], "extensionsRequired": ["EXT_nobody_knows"]})
    name = "gltf_unknown_required_extension.gltf"
    case(name, ["info", write(out, name, json.dumps(g))], 3, "EXT_nobody_knows")
    g = triangle_gltf(extra={"extensionsUsed": ["EXT_nobody_knows"]})
    name = "gltf_unknown_used_extension.gltf"
    case(name, ["info", write(out, name, json.dumps(g))], 0, "")
    # Valid models far outside the sizes flowfold computes with are refused by their size, not as empty;
    # inside the range they unfold.
    for k, code in (("1e-160", 4), ("1e200", 4), ("1e-300", 4), ("1e300", 4), ("1e-40", 4), ("1e40", 4),
                    ("1e-25", 0), ("1e25", 0)):
        name = "cube_scale_%s.obj" % k
        write(out, name, scaled_cube(float(k)))
        case(name, ["{dir}/" + name, "--quiet", "--net-json", "{dir}/%s.json" % name], code,
             "largest side" if code else "")
    os.makedirs(os.path.join(out, "a_folder"), exist_ok=True)
    write(out, "cube.obj", CUBE_OBJ)
    case("profile_directory", ["{dir}/cube.obj", "-o", "{dir}/p.pdf", "--profile", "{dir}/a_folder"], 2,
         "is a directory")
    case("profile_dev_zero", ["{dir}/cube.obj", "-o", "{dir}/p.pdf", "--profile", "/dev/zero"], 2,
         "not a regular file")
    case("output_directory", ["{dir}/cube.obj", "--net-json", "{dir}/a_folder"], 6, "is a directory")
    case("output_missing_folder", ["{dir}/cube.obj", "-o", "{dir}/no/such/folder/x.pdf"], 6, "does not exist")
    case("model_directory", ["info", "{dir}/a_folder"], 3, "is a directory")
    case("model_dev_zero", ["info", "/dev/zero"], 3, "not a regular file")

    with open(os.path.join(out, "cases.json"), "w") as f:
        for c in CASES:
            f.write(json.dumps(c) + "\n")


if __name__ == "__main__":
    main()
