# The seams of Blender's Export Paper Model add-on (io_export_paper_model, shipped with Debian's blender) on one
# model, for the side by side in bench/flat_seams.py (a benchmark script, outside the product):
#   blender --background --factory-startup --python bench/blender_seams.py -- MODEL
# The model is imported (OBJ, STL, glTF/GLB, PLY), welded as flowfold welds (corners closer than 1e-7 of the
# bounding-box diagonal become one vertex), scaled to a diagonal of 1000 units (the add-on refuses edges and
# faces below 1e-6 units, which real models in metres fail; the figures below do not depend on the scale) and
# unfolded by the add-on's Unfold operator with its defaults. The add-on marks every edge it cuts as a seam
# (Mesh.mark_cuts: Edge.is_main_cut and not a boundary edge); edges whose two sides it joins again on the same
# island segment are not cut (its join() merges them), as flowfold's closed cuts. Counted, as flowfold counts
# them: manifold edges (two faces) only.
# Where the add-on refuses the mesh (it refuses faces of zero area, which flowfold unfolds), its own advice is
# followed once: the degenerate faces are dissolved (Mesh > Clean Up > Degenerate Dissolve, at the weld's
# distance) and the mesh unfolded again; "repaired N" then says how many faces that removed.
# Prints one line:
#   "faces F cut_edges C cut_length L area A flat_cuts N flat_cut_length FL islands I seconds S[ repaired N]"
# (lengths and area in the model's own units) or "failed: REASON".
import math
import os
import sys
import time

import bmesh
import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blender_common import import_joined  # noqa: E402

FLAT_DEGREES = 0.5  # a cut is flat when its two faces bend less than this (flowfold's flat-face tolerance)

argv = sys.argv[sys.argv.index("--") + 1:]
model = argv[0]
obj = import_joined(model, gltf_merge_vertices=True)
if obj is None:
    print("failed: no mesh imported")
    sys.exit(0)

# Units of the file: the importers may scale (glTF is in metres, as its file); measure there, then scale up.
xs = [v.co for v in obj.data.vertices]
lo = [min(c[i] for c in xs) for i in range(3)]
hi = [max(c[i] for c in xs) for i in range(3)]
diagonal = math.sqrt(sum((hi[i] - lo[i]) ** 2 for i in range(3)))
factor = 1000.0 / diagonal
obj.scale = (factor, factor, factor)
bpy.ops.object.transform_apply(location=False, rotation=False, scale=True)

bpy.ops.object.mode_set(mode="EDIT")
bpy.ops.mesh.select_all(action="SELECT")
bpy.ops.mesh.remove_doubles(threshold=1e-7 * 1000.0)
bpy.ops.mesh.mark_seam(clear=True)  # the add-on keeps marked seams cut
bpy.ops.object.mode_set(mode="OBJECT")



def unfold():
    """The add-on's Unfold operator on the whole mesh: None, or why it refused."""
    bpy.ops.object.mode_set(mode="EDIT")
    bpy.ops.mesh.select_all(action="SELECT")
    try:
        result = bpy.ops.mesh.unfold()
    except RuntimeError as e:  # it reports invalid geometry (zero-area faces) as an error
        result = " ".join(str(e).split())
    bpy.ops.object.mode_set(mode="OBJECT")
    return None if result == {"FINISHED"} else str(result)


faces_before = len(obj.data.polygons)
start = time.time()
refused = unfold()
repaired = ""
if refused:
    # What the add-on tells its user to do: dissolve the zero-area faces (at the weld's distance), then again.
    bpy.ops.object.mode_set(mode="EDIT")
    bpy.ops.mesh.select_all(action="SELECT")
    bpy.ops.mesh.dissolve_degenerate(threshold=1e-7 * 1000.0)
    bpy.ops.mesh.mark_seam(clear=True)
    bpy.ops.object.mode_set(mode="OBJECT")
    repaired = " repaired %d" % (faces_before - len(obj.data.polygons))
    start = time.time()
    refused = unfold()
seconds = time.time() - start
if refused:
    print("failed: %s" % refused[:200])
    sys.exit(0)

bm = bmesh.new()
bm.from_mesh(obj.data)
bm.normal_update()
cut_edges = flat_cuts = 0
cut_length = flat_cut_length = 0.0
cos_flat = math.cos(math.radians(FLAT_DEGREES))
for e in bm.edges:
    if len(e.link_faces) != 2 or not e.seam:
        continue
    length = e.calc_length() / factor
    cut_edges += 1
    cut_length += length
    a, b = e.link_faces
    if a.normal.dot(b.normal) > cos_flat:
        flat_cuts += 1
        flat_cut_length += length
area = sum(f.calc_area() for f in bm.faces) / factor ** 2
print("faces %d cut_edges %d cut_length %.9g area %.9g flat_cuts %d flat_cut_length %.9g islands %d seconds %.2f%s" % (
    len(bm.faces), cut_edges, cut_length, area, flat_cuts, flat_cut_length, len(obj.data.paper_island_list),
    seconds, repaired))
