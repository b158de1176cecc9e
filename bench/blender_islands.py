# The island count of Blender's Export Paper Model add-on (io_export_paper_model, shipped with Debian's blender) on
# one model, to compare with flowfold's piece count (issue 20 item 2; a benchmark script, outside the product):
#   blender --background --factory-startup --python bench/blender_islands.py -- MODEL
# MODEL: .obj, .ply, .stl, .glb/.gltf, imported by Blender's own importer (no weld or repair, so its surface can
# differ from the one flowfold reads: docs/benchmarks.md says by how much). All mesh objects are joined into one,
# then unfolded with the add-on's defaults (its greedy islands: no page, no export). Prints one line:
# "faces F islands N seconds S" (or "failed: REASON").
import sys
import time

import addon_utils
import bpy

model = sys.argv[sys.argv.index("--") + 1]
addon_utils.enable("io_export_paper_model", default_set=True)
bpy.ops.object.select_all(action="SELECT")
bpy.ops.object.delete()
lower = model.lower()
if lower.endswith(".ply"):
    bpy.ops.import_mesh.ply(filepath=model)
elif lower.endswith(".stl"):
    bpy.ops.import_mesh.stl(filepath=model)
elif lower.endswith(".glb") or lower.endswith(".gltf"):
    bpy.ops.import_scene.gltf(filepath=model)
elif hasattr(bpy.ops.wm, "obj_import"):
    bpy.ops.wm.obj_import(filepath=model)
else:
    bpy.ops.import_scene.obj(filepath=model)
meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
bpy.ops.object.select_all(action="DESELECT")
for o in meshes:
    o.select_set(True)
bpy.context.view_layer.objects.active = meshes[0]
if len(meshes) > 1:
    bpy.ops.object.join()
obj = bpy.context.view_layer.objects.active
bpy.ops.object.transform_apply(location=True, rotation=True, scale=True)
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
    bpy.ops.object.mode_set(mode="EDIT")
    bpy.ops.mesh.select_all(action="SELECT")
    bpy.ops.mesh.unfold()
    bpy.ops.object.mode_set(mode="OBJECT")
    print("faces %d islands %d seconds %.2f" % (faces, len(obj.data.paper_island_list), time.time() - start))
except Exception as e:
    print("failed: %s" % str(e).splitlines()[0])
