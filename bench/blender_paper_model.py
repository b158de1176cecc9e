# Blender's Export Paper Model add-on (io_export_paper_model, shipped with Debian's blender) on one model, for
# a side-by-side comparison with flowfold (a benchmark script, outside the product):
#   blender --background --factory-startup --python bench/blender_paper_model.py -- MODEL.obj HEIGHT_MM OUT.pdf
# The model is scaled so that its height (the OBJ's Y, Blender's Z after import) is HEIGHT_MM on paper, unfolded
# with the add-on's defaults, and exported to an A4 PDF with a 10 mm margin (flowfold's default) and 5 mm tabs.
# Prints one line: "islands N pages P seconds S" (or "failed: REASON").
import sys
import time

import addon_utils
import bpy

argv = sys.argv[sys.argv.index("--") + 1:]
model, height_mm, out = argv[0], float(argv[1]), argv[2]
addon_utils.enable("io_export_paper_model", default_set=True)
bpy.ops.object.select_all(action="SELECT")
bpy.ops.object.delete()
if hasattr(bpy.ops.wm, "obj_import"):
    bpy.ops.wm.obj_import(filepath=model)
else:
    bpy.ops.import_scene.obj(filepath=model)
obj = bpy.context.selected_objects[0]
bpy.context.view_layer.objects.active = obj
bpy.ops.object.transform_apply(location=False, rotation=True, scale=True)  # the importer's axis turn
zs = [v.co.z for v in obj.data.vertices]
extent = max(zs) - min(zs)
# Modelled 100x larger and exported at scale 1/100 (the add-on's `scale`): its geometry checks use absolute
# limits (faces under 1e-6 square units are refused), which real models at paper size fail.
factor = 100 * height_mm / 1000.0 / extent
obj.scale = (obj.scale.x * factor, obj.scale.y * factor, obj.scale.z * factor)
bpy.ops.object.transform_apply(location=False, rotation=True, scale=True)
print("dimensions mm: %.1f %.1f %.1f" % tuple(10 * d for d in obj.dimensions))
start = time.time()
try:
    bpy.ops.object.mode_set(mode="EDIT")
    bpy.ops.mesh.select_all(action="SELECT")
    bpy.ops.mesh.unfold()
    bpy.ops.object.mode_set(mode="OBJECT")
    settings = bpy.context.scene.paper_model
    settings.use_auto_scale = False  # else the add-on picks its own scale to fit the largest island
    settings.scale = 100
    result = bpy.ops.export_mesh.paper_model(filepath=out, page_size_preset="A4", output_margin=0.01,
                                             sticker_width=0.005, file_format="PDF", scale=100)
    islands = len(obj.data.paper_island_list)
    if result != {"FINISHED"}:
        print("failed: export cancelled (islands %d)" % islands)
    else:
        import subprocess
        info = subprocess.run(["pdfinfo", out], capture_output=True, text=True).stdout
        pages = next((int(l.split()[-1]) for l in info.splitlines() if l.startswith("Pages:")), -1)
        print("islands %d pages %d seconds %.2f" % (islands, pages, time.time() - start))
except Exception as e:  # the add-on raises for an island larger than the page
    print("failed: %s" % str(e).splitlines()[0])
