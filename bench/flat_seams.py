#!/usr/bin/env python3
"""Seams before and after keeping flat faces whole and polishing (issue 17), on real models.

  python3 bench/flat_seams.py FLOWFOLD MODELS_DIR [RUNS]

For each model: `flowfold unfold MODEL --net-json` with `--flat-faces cut --no-polish` (before: every triangle
free, no polishing) and with the defaults (after), RUNS runs each, alternating. Prints the flat-cut share of the
cut length, glued edges, total cut length over sqrt(surface area), flat cuts and the median seconds.
"""
import json, math, os, statistics, subprocess, sys, tempfile, time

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


def run(flowfold, model, extra, out):
    t0 = time.monotonic()
    p = subprocess.run([flowfold, "unfold", model, "--net-json", out, "--quiet"] + extra, capture_output=True, text=True)
    seconds = time.monotonic() - t0
    if p.returncode != 0:
        return None, seconds
    with open(out) as f:
        return json.load(f), seconds


def main():
    flowfold, models_dir = sys.argv[1], sys.argv[2]
    runs = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    variants = [("before", ["--flat-faces", "cut", "--no-polish"]), ("after", []), ("after, no polish", ["--no-polish"])]
    print("| model | faces | flat faces | variant | flat cuts | flat share of cut length | glued edges | cut length / sqrt(area) | s (median of %d) |" % runs)
    print("| --- | ---: | ---: | --- | ---: | ---: | ---: | ---: | ---: |")
    with tempfile.TemporaryDirectory() as tmp:
        for rel in MODELS:
            model = os.path.join(models_dir, rel)
            if not os.path.exists(model):
                continue
            out = os.path.join(tmp, "net.json")
            times = {name: [] for name, _ in variants}
            nets = {}
            for _ in range(runs):
                for name, extra in variants:
                    net, s = run(flowfold, model, extra, out)
                    times[name].append(s)
                    nets[name] = net
            for name, _ in variants:
                net = nets[name]
                if net is None:
                    print("| %s | | | %s | failed | | | | |" % (os.path.basename(rel), name))
                    continue
                seams = net["seams"]
                share = seams["flat_cut_length"] / seams["cut_length"] if seams["cut_length"] > 0 else 0.0
                print("| %s | %d | %d | %s | %d | %.1f %% | %d | %.2f | %.2f |" % (
                    os.path.basename(rel), net["source"]["faces"], seams["flat_faces"], name, seams["flat_cuts"],
                    100 * share, seams["glued_edges"], seams["cut_length"] / math.sqrt(surface_area(net)),
                    statistics.median(times[name])))


if __name__ == "__main__":
    main()
