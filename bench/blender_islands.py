# The island count of Blender's Export Paper Model add-on (io_export_paper_model, shipped with Debian's blender) on
# one model, to compare with flowfold's piece count (issue 20 item 2; a benchmark script, outside the product):
#   blender --background --factory-startup --python bench/blender_islands.py -- MODEL
# MODEL: .obj, .ply, .stl, .glb/.gltf, imported by Blender's own importer (no weld or repair, so its surface can
# differ from the one flowfold reads: docs/benchmarks.md says by how much). All mesh objects are joined into one,
# then unfolded with the add-on's defaults (its greedy islands: no page, no export). Prints one line:
# "faces F islands N seconds S" (or "failed: REASON").
import os
import sys
import time

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blender_common import import_joined, unfold_all  # noqa: E402

model = sys.argv[sys.argv.index("--") + 1]
obj = import_joined(model)
if obj is None:
    print("failed: no mesh imported")
    sys.exit(0)
# The add-on refuses faces under 1e-6 square units: scaled so that the model is 1 000 units across.
extent = max(obj.dimensions)
obj.scale = (1000.0 / extent,) * 3
bpy.ops.object.transform_apply(location=False, rotation=False, scale=True)
bpy.ops.object.mode_set(mode="EDIT")
bpy.ops.mesh.select_all(action="SELECT")
bpy.ops.mesh.quads_convert_to_tris()  # flowfold unfolds triangles; the add-on would keep quads whole
bpy.ops.object.mode_set(mode="OBJECT")
faces = len(obj.data.polygons)
start = time.time()
try:
    unfold_all()
    print("faces %d islands %d seconds %.2f" % (faces, len(obj.data.paper_island_list), time.time() - start))
except Exception as e:
    print("failed: %s" % str(e).splitlines()[0])
