# bpy.ops.rivulet.import_cache (docs/blender.md "Import"): the bake of the active plane as a
# Volume object with the VDB sequence (frames aligned with the scene), a water mesh made from it
# by a Volume to Mesh modifier (grid `droplets`, threshold 0: the level set's zero crossing) on
# the pane, a water material (transmission, IOR 1.333), and compositor nodes reading the AOVs.

import bpy

from . import cache

WATER_IOR = 1.333


def _replace_object(name, data, collection):
    old = bpy.data.objects.get(name)
    if old is not None:
        bpy.data.objects.remove(old, do_unlink=True)
    obj = bpy.data.objects.new(name, data)
    collection.objects.link(obj)
    return obj


def water_material():
    mat = bpy.data.materials.get("Rivulet Water") or bpy.data.materials.new("Rivulet Water")
    mat.use_nodes = True
    bsdf = mat.node_tree.nodes.get("Principled BSDF")
    bsdf.inputs["Base Color"].default_value = (1.0, 1.0, 1.0, 1.0)
    # "Transmission" in Blender 3.x, "Transmission Weight" from 4.0 on
    transmission = "Transmission" if "Transmission" in bsdf.inputs else "Transmission Weight"
    bsdf.inputs[transmission].default_value = 1.0
    bsdf.inputs["Roughness"].default_value = 0.0
    bsdf.inputs["IOR"].default_value = WATER_IOR
    return mat


def volume_object(name, job, scene, matrix, collection):
    first = job.frames[0]
    volume = bpy.data.volumes.new(name)
    volume.filepath = job.vdb(first)
    volume.is_sequence = True
    volume.frame_duration = len(job.frames)
    volume.frame_start = scene.frame_start
    # Blender reads file number (scene frame - frame_start + 1 + offset).
    volume.frame_offset = first - 1
    volume.sequence_mode = "CLIP"
    obj = _replace_object(name, volume, collection)
    obj.matrix_world = matrix
    return obj


def mesh_object(name, volume_obj, collection):
    obj = _replace_object(name, bpy.data.meshes.new(name), collection)
    obj.matrix_world = volume_obj.matrix_world
    mod = obj.modifiers.new("Rivulet droplets", "VOLUME_TO_MESH")
    mod.object = volume_obj
    mod.grid_name = "droplets"
    mod.threshold = 0.0
    mod.resolution_mode = "GRID"
    mod.use_smooth_shade = True
    obj.data.materials.append(water_material())
    return obj


def compositor_nodes(scene, job):
    """An Image node with the AOV sequence (frames aligned with the scene) and a Viewer on its
    mask; the Render Layers -> Composite path is left as it is."""
    scene.use_nodes = True
    tree = scene.node_tree
    for node in [n for n in tree.nodes if n.name.startswith("Rivulet")]:
        tree.nodes.remove(node)
    image = bpy.data.images.load(job.aov(job.frames[0]), check_existing=True)
    image.source = "SEQUENCE"
    node = tree.nodes.new("CompositorNodeImage")
    node.name = node.label = "Rivulet AOVs"
    node.image = image
    node.frame_duration = len(job.frames)
    node.frame_start = scene.frame_start
    node.frame_offset = job.frames[0] - 1
    node.location = (-400, -300)
    viewer = tree.nodes.new("CompositorNodeViewer")
    viewer.name = viewer.label = "Rivulet Viewer"
    viewer.location = (0, -300)
    if node.outputs:
        tree.links.new(node.outputs[0], viewer.inputs[0])
    return node


class RIVULET_OT_import_cache(bpy.types.Operator):
    """Import the active plane's bake: VDB volume, water mesh, material, compositor nodes"""

    bl_idname = "rivulet.import_cache"
    bl_label = "Import Rivulet Bake"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        obj = context.active_object
        if obj is None or obj.type != "MESH":
            self.report({"ERROR"}, "select the plane that was baked")
            return {"CANCELLED"}
        scene = context.scene
        job, pane = cache.job_of(obj, scene)
        if not job.is_cached():
            self.report({"ERROR"}, f"Rivulet: no complete bake with these settings in "
                                   f"{job.folder}; bake first")
            return {"CANCELLED"}
        collection = obj.users_collection[0] if obj.users_collection else scene.collection
        vol = volume_object(f"{obj.name} rivulet volume", job, scene, pane.matrix, collection)
        vol.hide_render = True  # the mesh renders the water; the volume is for Houdini-like use
        mesh = mesh_object(f"{obj.name} rivulet water", vol, collection)
        compositor_nodes(scene, job)
        obj["rivulet_volume"] = vol.name
        obj["rivulet_mesh"] = mesh.name
        self.report({"INFO"}, f"Rivulet: imported {len(job.frames)} frames from {job.folder}")
        return {"FINISHED"}
