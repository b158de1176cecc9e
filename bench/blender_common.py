"""What the Blender scripts of bench/ share: the model imported as one mesh object, the add-on's Unfold.

Run inside Blender (`blender --background --factory-startup --python SCRIPT -- ARGS`); the scripts put this
folder on sys.path to import it.
"""
import os

import addon_utils
import bpy


def import_joined(model, gltf_merge_vertices=False):
    """Clears the scene, imports `model` by its extension, joins its meshes into one object with its transforms
    applied and makes it active. Returns the object, or None when no mesh came in."""
    addon_utils.enable("io_export_paper_model", default_set=True)
    bpy.ops.object.select_all(action="SELECT")
    bpy.ops.object.delete()
    ext = os.path.splitext(model)[1].lower()
    if ext == ".ply":
        bpy.ops.import_mesh.ply(filepath=model)
    elif ext == ".stl":
        bpy.ops.import_mesh.stl(filepath=model)
    elif ext in (".glb", ".gltf"):
        bpy.ops.import_scene.gltf(filepath=model, merge_vertices=gltf_merge_vertices)
    elif hasattr(bpy.ops.wm, "obj_import"):
        bpy.ops.wm.obj_import(filepath=model)
    else:
        bpy.ops.import_scene.obj(filepath=model)
    meshes = [o for o in bpy.context.scene.objects if o.type == "MESH"]
    if not meshes:
        return None
    bpy.ops.object.select_all(action="DESELECT")
    for o in meshes:
        o.select_set(True)
    bpy.context.view_layer.objects.active = meshes[0]
    if len(meshes) > 1:
        bpy.ops.object.join()
    obj = bpy.context.view_layer.objects.active
    bpy.ops.object.transform_apply(location=True, rotation=True, scale=True)
    return obj


def unfold_all():
    """The add-on's Unfold on every face of the active object, back in object mode after."""
    bpy.ops.object.mode_set(mode="EDIT")
    bpy.ops.mesh.select_all(action="SELECT")
    try:
        bpy.ops.mesh.unfold()
    finally:
        bpy.ops.object.mode_set(mode="OBJECT")
