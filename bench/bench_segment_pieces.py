#!/usr/bin/env python3
"""Pieces against the bound max(components, ceil(faces / 500)) at the main job's defaults (issue 20 item 2).

  bench_segment_pieces.py --flowfold build/src/flowfold --models LIST --out DIR [-- EXTRA FLOWFOLD FLAGS]

Runs `flowfold MODEL -o DIR/N.pdf --net-json DIR/N.json --verbose` for each model file of LIST (one path a
line; N its line number), then prints a Markdown table of every model with more than one piece or component:
faces unfolded, components of the mesh that was unfolded (the net JSON's mesh.faces joined across shared
edges), the bound, pieces, slits cut open (part_slits' warning), thin parts flattened / made as their skin,
how Tabu's pieces were finished (the summary), seconds. A program, not a test.
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import time


def components(faces):
    """Edge-connected components of a triangle list (a piece never crosses from one to another)."""
    parent = list(range(len(faces)))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    first_face = {}
    for i, t in enumerate(faces):
        for k in range(3):
            edge = (min(t[k], t[(k + 1) % 3]), max(t[k], t[(k + 1) % 3]))
            if edge in first_face:
                a, b = find(i), find(first_face[edge])
                if a != b:
                    parent[a] = b
            else:
                first_face[edge] = i
    return len({find(i) for i in range(len(faces))})


def count(pattern, text):
    m = re.search(pattern, text)
    return int(m.group(1)) if m else 0


def measure(flowfold, model, stem, extra):
    t0 = time.monotonic()
    with open(stem + ".err", "w") as err:
        rc = subprocess.call([flowfold, model, "-o", stem + ".pdf", "--net-json", stem + ".json", "--verbose"] + extra,
                             stderr=err)
    seconds = time.monotonic() - t0
    if rc != 0 or not os.path.exists(stem + ".json"):
        return None
    net = json.load(open(stem + ".json"))
    text = open(stem + ".err").read()
    faces = net["mesh"]["faces"]
    comp = components(faces)
    tally = re.search(r"Tabu's [0-9 ]+pieces?: ([^;]*);", text)
    return dict(model=model, faces=len(faces), components=comp, bound=max(comp, math.ceil(len(faces) / 500)),
                pieces=len(net["pieces"]), slits=count(r"cut (\d+) slit\(s\) open", text),
                thin=count(r"(\d+) parts? thinner than", text), skins=count(r"(\d+) parts? with walls thinner", text),
                tally=tally.group(1) if tally else "", seconds=seconds)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--flowfold", required=True)
    parser.add_argument("--models", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("extra", nargs="*")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    models = [line.strip() for line in open(args.models) if line.strip()]
    rows = []
    for n, model in enumerate(models, 1):
        row = measure(args.flowfold, model, os.path.join(args.out, str(n)), args.extra)
        if row is None:
            print(f"{model}: no net", file=sys.stderr)
            continue
        rows.append(row)
    json.dump(rows, open(os.path.join(args.out, "rows.json"), "w"), indent=1)
    print("| model | faces | components | bound | pieces | slits cut | thin / skin | Tabu's pieces | s |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | --- | --- | ---: |")
    for r in rows:
        if r["pieces"] > 1 or r["components"] > 1:
            print(f"| {os.path.basename(r['model'])} | {r['faces']} | {r['components']} | {r['bound']} | {r['pieces']} | "
                  f"{r['slits']} | {r['thin']} / {r['skins']} | {r['tally']} | {r['seconds']:.1f} |")
    met = sum(r["pieces"] <= r["bound"] for r in rows)
    print(f"\n{met} of {len(rows)} models within the bound; over it: "
          + (", ".join(os.path.basename(r["model"]) for r in rows if r["pieces"] > r["bound"]) or "none"))


if __name__ == "__main__":
    main()
