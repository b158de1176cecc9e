#!/usr/bin/env python3
"""Seams before and after keeping flat faces whole and polishing (issue 17), on real models.

  python3 bench/flat_seams.py FLOWFOLD MODELS_DIR [RUNS] [--blender] [--baseline OTHER_FLOWFOLD] [--models A,B]

For each model: `flowfold unfold MODEL --net-json` with `--flat-faces cut --no-polish` (before: every triangle
free, no polishing) and with the defaults (after), RUNS runs each, alternating. Prints the flat-cut share of the
cut length, glued edges, total cut length over sqrt(surface area), flat cuts and the median seconds.

--baseline adds a row for another build's defaults (the same model, runs alternating with the others), for
the before/after of a change; --models keeps the models whose path contains one of the words.

With --blender, Blender's Export Paper Model unfolds the very mesh flowfold unfolded (the welded triangles of the
"after" net's `mesh`, written as OBJ) once, right after flowfold's runs (bench/blender_seams.py, under `nice`),
and its row is added. Flat cuts are counted two ways: by flat face (flowfold's figure: both sides in one flat
face) and by bend (both faces within 0.5 degrees of each other, the only count Blender's cuts allow); the second
is counted for every row from the net's own geometry, the same rule for both tools.
"""
import json, math, os, statistics, subprocess, sys, tempfile, time

FLAT_DEGREES = 0.5

MODELS = [
    "assimp-testmodels/root/usr/share/assimp/models/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb",
    "assimp-testmodels/root/usr/share/assimp/models/OBJ/box.obj",
    "assimp-testmodels/root/usr/share/assimp/models/OBJ/regr01.obj",
    "assimp-testmodels/root/usr/share/assimp/models/STL/3DSMaxExport.STL",
    "assimp-testmodels/root/usr/share/assimp/models/glTF2/draco/2CylinderEngine.gltf",
    "openscad-testing-data/root/usr/share/openscad/testdata/scad/3D/features/import.stl",
    "openscad-testing-data/root/usr/share/openscad/testdata/manual/issue214/cube2.stl",
    "openscad-testing-data/root/usr/share/openscad/testdata/scad/misc/bad-stl-tardis.stl",
    "openscad-testing-data/root/usr/share/openscad/testdata/scad/misc/bad-stl-pcbvicebar.stl",
    "openscad-testing-data/root/usr/share/openscad/testdata/scad/misc/bad-stl-wing.stl",
    "assimp-testmodels/root/usr/share/assimp/models/STL/Spider_binary.stl",
    "bunny/bunny.obj",
]


def surface_area(net):
    area = 0.0
    for piece in net["pieces"]:
        for f in piece["faces"]:
            a, b, c = f["xyz"]
            u = [b[i] - a[i] for i in range(3)]
            v = [c[i] - a[i] for i in range(3)]
            cr = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
            area += 0.5 * math.sqrt(sum(x * x for x in cr))
    return area


def bend_flat_cuts(net):
    """Cut edges of the net whose two faces bend less than FLAT_DEGREES, and the cut length (model units), counted
    from the net alone: a manifold edge is a hinge when one face is the other's parent, closed when both sides
    land on the same 2D segment of one piece, else cut (as flowfold's cut_figures)."""
    mesh = net["mesh"]
    verts, faces, ids = mesh["vertices"], mesh["faces"], mesh["face_ids"]
    index_of = {fid: i for i, fid in enumerate(ids)}
    parent, piece, uv = {}, {}, {}
    for p, pc in enumerate(net["pieces"]):
        for f in pc["faces"]:
            i = index_of[f["face"]]
            parent[i] = index_of.get(f["parent"], -1)
            piece[i] = p
            uv[i] = {faces[i][k]: f["uv"][k] for k in range(3)}

    def normal(i):
        a, b, c = (verts[v] for v in faces[i])
        u = [b[j] - a[j] for j in range(3)]
        w = [c[j] - a[j] for j in range(3)]
        n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
        m = math.sqrt(sum(x * x for x in n)) or 1.0
        return [x / m for x in n]

    sides = {}
    for i, f in enumerate(faces):
        for k in range(3):
            a, b = f[k], f[(k + 1) % 3]
            sides.setdefault((min(a, b), max(a, b)), []).append(i)
    cos_flat = math.cos(math.radians(FLAT_DEGREES))
    flat = 0
    cut_length = 0.0
    for (a, b), fs in sides.items():
        if len(fs) != 2:
            continue
        f, g = fs
        if parent[f] == g or parent[g] == f:
            continue
        length = math.dist(verts[a], verts[b])
        scale = max(math.dist(uv[f][a], uv[f][b]), 1e-300)
        if piece[f] == piece[g] and all(math.dist(uv[f][v], uv[g][v]) <= 1e-9 * scale for v in (a, b)):
            continue
        cut_length += length
        if sum(x * y for x, y in zip(normal(f), normal(g))) > cos_flat:
            flat += 1
    return flat, cut_length


def write_obj(net, path):
    with open(path, "w") as out:
        for v in net["mesh"]["vertices"]:
            out.write("v %.17g %.17g %.17g\n" % tuple(v))
        for f in net["mesh"]["faces"]:
            out.write("f %d %d %d\n" % tuple(v + 1 for v in f))


def run_blender(net, tmp):
    obj = os.path.join(tmp, "mesh.obj")
    write_obj(net, obj)
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "blender_seams.py")
    t0 = time.monotonic()
    p = subprocess.run(["nice", "blender", "--background", "--factory-startup", "--python", script, "--", obj],
                       capture_output=True, text=True)
    seconds = time.monotonic() - t0
    for line in p.stdout.splitlines():
        if line.startswith("faces "):
            words = line.split()
            return {words[i]: float(words[i + 1]) for i in range(0, len(words), 2)}, seconds
        if line.startswith("failed"):
            return line, seconds
    return "failed: no figures (exit %d)" % p.returncode, seconds


def run(flowfold, model, extra, out):
    t0 = time.monotonic()
    p = subprocess.run([flowfold, "unfold", model, "--net-json", out, "--quiet"] + extra, capture_output=True, text=True)
    seconds = time.monotonic() - t0
    if p.returncode != 0:
        return None, seconds
    with open(out) as f:
        return json.load(f), seconds


def option(args, name):
    """The value of `name VALUE` in args (removed from them), or None."""
    if name not in args:
        return None
    i = args.index(name)
    value = args[i + 1]
    del args[i:i + 2]
    return value


def main():
    args = [a for a in sys.argv[1:] if a != "--blender"]
    blender = "--blender" in sys.argv[1:]
    baseline = option(args, "--baseline")
    only = option(args, "--models")
    flowfold, models_dir = args[0], args[1]
    runs = int(args[2]) if len(args) > 2 else 3
    variants = [("before", flowfold, ["--flat-faces", "cut", "--no-polish"]), ("after", flowfold, []),
                ("after, no polish", flowfold, ["--no-polish"])]
    if baseline:  # another build's defaults, for the before/after of a change
        variants.insert(1, ("baseline build", baseline, []))
    print("| model | faces | flat faces | variant | flat cuts | cuts bending < %.1f° | flat share of cut length | glued edges | cut length / sqrt(area) | s (median of %d) |" % (FLAT_DEGREES, runs))
    print("| --- | ---: | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: |", flush=True)
    with tempfile.TemporaryDirectory() as tmp:
        for rel in MODELS:
            if only and not any(word in rel for word in only.split(",")):
                continue
            model = os.path.join(models_dir, rel)
            if not os.path.exists(model):
                continue
            out = os.path.join(tmp, "net.json")
            times = {name: [] for name, _, _ in variants}
            nets = {}
            for _ in range(runs):
                for name, binary, extra in variants:
                    net, s = run(binary, model, extra, out)
                    times[name].append(s)
                    nets[name] = net
            for name, _, _ in variants:
                net = nets[name]
                if net is None:
                    print("| %s | | | %s | failed | | | | | |" % (os.path.basename(rel), name))
                    continue
                seams = net["seams"]
                share = seams["flat_cut_length"] / seams["cut_length"] if seams["cut_length"] > 0 else 0.0
                bend_flat, length = bend_flat_cuts(net)
                if abs(length - seams["cut_length"]) > 1e-6 * max(1.0, length):
                    sys.exit("%s: cut length %g counted here, %g in the net" % (rel, length, seams["cut_length"]))
                label = name + (", %d overlaps" % net["overlaps"] if net["overlaps"] else "")
                print("| %s | %d | %d | %s | %d | %d | %.1f %% | %d | %.2f | %.2f |" % (
                    os.path.basename(rel), net["source"]["faces"], seams["flat_faces"], label, seams["flat_cuts"],
                    bend_flat, 100 * share, seams["glued_edges"], seams["cut_length"] / math.sqrt(surface_area(net)),
                    statistics.median(times[name])), flush=True)
            if blender and nets["after"] is not None:
                b, s = run_blender(nets["after"], tmp)
                if isinstance(b, str):
                    print("| %s | | | Blender | %s | | | | | %.2f |" % (os.path.basename(rel), b, s), flush=True)
                    continue
                share = b["flat_cut_length"] / b["cut_length"] if b["cut_length"] > 0 else 0.0
                repaired = ", %d faces dissolved" % b["repaired"] if "repaired" in b else ""
                print("| %s | %d | | Blender (%d islands%s) | | %d | %.1f %% | %d cut edges | %.2f | %.2f (unfold %.2f) |" % (
                    os.path.basename(rel), b["faces"], b["islands"], repaired, b["flat_cuts"], 100 * share, b["cut_edges"],
                    b["cut_length"] / math.sqrt(b["area"]), s, b["seconds"]), flush=True)


if __name__ == "__main__":
    main()
