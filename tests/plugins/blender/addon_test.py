# Headless test of the Blender add-on (docs/blender.md), run as
#   blender -b --factory-startup --python addon_test.py -- ZIP OUT_DIR [IMAGE]
# OUT_DIR is emptied first.
# The add-on installs from the build's zip and enables; it bakes a tilted 0.3 x 0.2 m plane for
# 12 frames; the imported volume has a `droplets` grid, the water mesh lies on the plane within
# a voxel, the material is water; and a small Cycles CPU render of frame 12 differs from the dry
# render inside the drops by more than two dry renders with different seeds differ, and matches
# it outside them. Exits non-zero with a message on any failure. IMAGE: also save the wet render
# there (docs/images/blender-frame.png is made so).
import math
import os
import shutil
import sys
import time

import addon_utils
import bpy
import numpy as np
from mathutils import Vector

args = sys.argv[sys.argv.index("--") + 1:]
ZIP, OUT = args[0], args[1]
IMAGE = args[2] if len(args) > 2 else ""
VOXEL_MM = 0.25
TILT_DEG = 60.0
RES = (96, 72)


def fail(message):
    print("FAIL:", message, flush=True)
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)
    print("ok:", message, flush=True)


def install_addon():
    bpy.ops.preferences.addon_install(filepath=ZIP, overwrite=True)
    names = [m.__name__ for m in addon_utils.modules() if m.__name__ == "rivulet_blender"]
    check(names == ["rivulet_blender"], "the zip installs the add-on rivulet_blender")
    bpy.ops.preferences.addon_enable(module="rivulet_blender")
    check(hasattr(bpy.ops.rivulet, "bake") and hasattr(bpy.ops.rivulet, "import_cache"),
          "enabled: bpy.ops.rivulet.bake and bpy.ops.rivulet.import_cache exist")


def check_pane_geometry():
    """The pane a plane reads as, worked out by hand for a 0.15 x 0.1 m window facing -Y."""
    from rivulet_blender import pane as pane_module
    bpy.ops.mesh.primitive_plane_add(size=1)
    plane = bpy.context.active_object
    plane.scale = (0.15, 0.1, 1)
    plane.rotation_euler = (math.radians(90), 0, 0)  # its normal: world -Y
    bpy.context.view_layer.update()
    close = lambda a, b: (Vector(a) - Vector(b)).length < 1e-6
    p = pane_module.pane_of(plane, "FRONT", (0, -1, 0), 0.005)
    # seen from -Y: x right is world +X, y up is world +Z; the wet surface z = 0 on the plane
    check(p.drops_side == "near" and abs(p.tilt_deg - 90) < 1e-4 and
          abs(p.width_m - 0.15) < 1e-6 and abs(p.height_m - 0.1) < 1e-6 and
          close(p.matrix @ Vector((0, 0, 0)), (-0.075, 0, -0.05)) and
          close(p.matrix @ Vector((0.15, 0.1, 0.002)), (0.075, -0.002, 0.05)),
          "a window with the camera on its wet side: near, 90 degrees, corners in place")
    p = pane_module.pane_of(plane, "FRONT", (0, 1, 0), 0.005)
    # seen from +Y: x right is world -X; the far face z = -thickness lies on the plane, caps
    # (z below it) hang away from the camera, towards -Y
    check(p.drops_side == "far" and
          close(p.matrix @ Vector((0, 0, -0.005)), (0.075, 0, -0.05)) and
          close(p.matrix @ Vector((0, 0, -0.007)), (0.075, -0.002, -0.05)),
          "the camera on the dry side: far, caps hanging away from it")
    p = pane_module.pane_of(plane, "BACK", (0, 1, 0), 0.005)
    check(p.drops_side == "near" and abs(p.tilt_deg - 90) < 1e-4, "the back face wet: near")
    for rx, face, tilt in ((0, "FRONT", 0), (0, "BACK", 180), (180, "FRONT", 180),
                           (120, "FRONT", 120), (60, "BACK", 120)):
        plane.rotation_euler = (math.radians(rx), 0, 0)
        bpy.context.view_layer.update()
        got = pane_module.pane_of(plane, face, None).tilt_deg
        check(abs(got - tilt) < 1e-4, f"rotated {rx} deg, {face} face wet: tilt {tilt} ({got:.4f})")
    bpy.data.objects.remove(plane, do_unlink=True)


def build_scene():
    scene = bpy.context.scene
    for obj in list(bpy.data.objects):
        if obj.type != "CAMERA":
            bpy.data.objects.remove(obj, do_unlink=True)
    bpy.ops.mesh.primitive_plane_add(size=1, location=(0, 0, 0))
    pane = bpy.context.active_object
    pane.name = "Pane"
    pane.scale = (0.3, 0.2, 1)
    pane.rotation_euler = (math.radians(TILT_DEG), 0, 0)
    bpy.context.view_layer.update()
    n = (pane.matrix_world.to_3x3() @ Vector((0, 0, 1))).normalized()
    camera = scene.camera
    camera.location = n * 0.3
    camera.rotation_euler = (-n).to_track_quat("-Z", "Y").to_euler()
    camera.data.lens = 100
    pane.hide_render = True  # the glass itself is not rendered: only the water on it
    # An emitting checkerboard behind the pane: the only light, so the dry render is exact.
    bpy.ops.mesh.primitive_plane_add(size=2, location=tuple(-n * 0.2),
                                     rotation=pane.rotation_euler)
    backdrop = bpy.context.active_object
    backdrop.name = "Backdrop"
    mat = bpy.data.materials.new("Checker")
    mat.use_nodes = True
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    nodes.remove(nodes["Principled BSDF"])
    checker = nodes.new("ShaderNodeTexChecker")
    checker.inputs["Scale"].default_value = 60
    checker.inputs["Color1"].default_value = (1, 0.9, 0.6, 1)
    checker.inputs["Color2"].default_value = (0.05, 0.1, 0.3, 1)
    emission = nodes.new("ShaderNodeEmission")
    links.new(checker.outputs["Color"], emission.inputs["Color"])
    links.new(emission.outputs["Emission"], nodes["Material Output"].inputs["Surface"])
    backdrop.data.materials.append(mat)
    scene.world.use_nodes = True
    scene.world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0
    scene.frame_start, scene.frame_end = 1, 12
    bpy.context.view_layer.objects.active = pane
    pane.select_set(True)
    s = pane.rivulet
    s.rain_mm_h = 150
    s.seed = 3
    s.resolution = 300
    s.voxel_mm = VOXEL_MM
    return pane, n


def bake_and_import(pane):
    t0 = time.monotonic()
    check(bpy.ops.rivulet.bake() == {"FINISHED"}, "bake finishes headless")
    first_s = time.monotonic() - t0
    folder = pane.rivulet.last_cache
    check(folder.startswith(os.path.join(OUT, "rivulet_cache")),
          f"the cache is beside the .blend ({folder})")
    for f in (1, 12):
        check(os.path.exists(os.path.join(folder, f"aov.{f:04d}.exr")) and
              os.path.exists(os.path.join(folder, f"drops.{f:04d}.vdb")), f"frame {f} baked")
    import rivulet  # the module backend put it on sys.path
    config = rivulet.Config(os.path.join(folder, "config.yaml"))
    # (Blender's matrices are single precision)
    tilt, w, h = config["pane.tilt_deg"], config["pane.width_m"], config["pane.height_m"]
    check(abs(tilt - TILT_DEG) < 1e-4 and config["pane.drops_side"] == "near" and
          abs(w - 0.3) < 1e-6 and abs(h - 0.2) < 1e-6,
          f"({w}, {h}, {tilt}, {config['pane.drops_side']}): the pane reads as 0.3 x 0.2 m, tilted 60 degrees, drops on the camera's side (near)")
    stamp = os.path.getmtime(os.path.join(folder, "drops.0012.vdb"))
    check(bpy.ops.rivulet.bake() == {"FINISHED"}, "a second bake finishes")
    check(os.path.getmtime(os.path.join(folder, "drops.0012.vdb")) == stamp,
          "a rerun with the same settings reuses the cache (files untouched)")
    print(f"bake took {first_s:.1f} s", flush=True)
    check_executable_backend(pane, folder)
    check(bpy.ops.rivulet.import_cache() == {"FINISHED"}, "import finishes")


def check_executable_backend(pane, module_folder):
    """The same settings baked through `rivulet sim` give the same AOVs as through the module."""
    prefs = bpy.context.preferences.addons["rivulet_blender"].preferences
    prefs.backend = "EXECUTABLE"
    pane.rivulet.cache_dir = os.path.join(OUT, "executable_cache")
    try:
        check(bpy.ops.rivulet.bake() == {"FINISHED"}, "bake through the executable finishes")
        import rivulet  # the module backend put it on sys.path
        for f in (1, 12):
            a = rivulet.read_aov(os.path.join(module_folder, f"aov.{f:04d}.exr"))
            b = rivulet.read_aov(os.path.join(OUT, "executable_cache", f"aov.{f:04d}.exr"))
            check(all(np.array_equal(a[c], b[c]) for c in a.channels) and
                  a.attributes["rivulet/configHash"] == b.attributes["rivulet/configHash"],
                  f"frame {f}: the executable's AOVs equal the module's")
    finally:
        prefs.backend = "AUTO"
        pane.rivulet.cache_dir = ""


def check_import(pane, n):
    scene = bpy.context.scene
    scene.frame_set(12)
    vol = bpy.data.objects[pane["rivulet_volume"]]
    mesh_obj = bpy.data.objects[pane["rivulet_mesh"]]
    check(vol.type == "VOLUME" and vol.data.is_sequence, "a Volume object with the VDB sequence")
    vol.data.grids.load()
    check(vol.data.grids.frame == 12 and
          vol.data.grids.frame_filepath.endswith("drops.0012.vdb"),
          f"scene frame 12 shows drops.0012.vdb ({vol.data.grids.frame_filepath})")
    check("droplets" in [g.name for g in vol.data.grids], "the volume has a droplets grid")
    mod = mesh_obj.modifiers[0]
    check(mod.type == "VOLUME_TO_MESH" and mod.grid_name == "droplets" and mod.threshold == 0,
          "the mesh is a Volume to Mesh of grid droplets at threshold 0")
    dg = bpy.context.evaluated_depsgraph_get()
    evaluated = mesh_obj.evaluated_get(dg)
    m = evaluated.to_mesh()
    verts = [evaluated.matrix_world @ v.co for v in m.vertices]
    evaluated.to_mesh_clear()
    check(len(verts) > 100, f"the water mesh of frame 12 has vertices ({len(verts)})")
    centre = pane.matrix_world.translation
    heights = [(v - centre).dot(n) for v in verts]
    voxel = VOXEL_MM * 1e-3
    check(min(heights) > -voxel, f"no water below the plane's wet face (min {min(heights):.5f} m)")
    check(min(heights) < voxel, f"the water touches the plane (min {min(heights):.5f} m)")
    check(max(heights) < 0.006, f"caps are millimetres high (max {max(heights):.5f} m)")
    # Drops stand on the pane: a cap at a side or the top may reach over its edge by its radius
    # (< 5 mm); below the bottom edge run drops that left the pane, until their lifetime ends.
    local = [pane.matrix_world.inverted() @ v for v in verts]
    side = max(abs(p.x) for p in local) * 0.3 - 0.15
    top = max(p.y for p in local) * 0.2 - 0.1
    check(side < 0.005 and top < 0.005,
          f"the water lies on the pane (reaching {side:.4f} m past its sides, {top:.4f} m "
          "past its top)")
    mat = mesh_obj.data.materials[0]
    bsdf = mat.node_tree.nodes["Principled BSDF"]
    check(abs(bsdf.inputs["IOR"].default_value - 1.333) < 1e-6 and
          bsdf.inputs["Transmission"].default_value == 1.0, "the water material: IOR 1.333, "
          "transmission 1")
    tree = scene.node_tree
    check(any(nd.type == "IMAGE" and nd.image and nd.image.source == "SEQUENCE"
              for nd in tree.nodes), "a compositor Image node reads the AOV sequence")
    return mesh_obj


def render(path, seed):
    scene = bpy.context.scene
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = 16
    scene.cycles.use_denoising = False
    scene.cycles.seed = seed
    scene.render.resolution_x, scene.render.resolution_y = RES
    scene.render.resolution_percentage = 100
    scene.render.use_compositing = False
    scene.render.image_settings.file_format = "OPEN_EXR"
    scene.render.filepath = path
    bpy.ops.render.render(write_still=True)
    image = bpy.data.images.load(path)
    pixels = np.empty(len(image.pixels), dtype=np.float32)
    image.pixels.foreach_get(pixels)
    bpy.data.images.remove(image)
    return pixels.reshape(RES[1], RES[0], 4)[:, :, :3]


def check_render(mesh_obj):
    mesh_obj.hide_render = True
    dry0 = render(os.path.join(OUT, "dry0.exr"), 0)
    dry1 = render(os.path.join(OUT, "dry1.exr"), 1)
    mesh_obj.hide_render = False
    wet = render(os.path.join(OUT, "wet.exr"), 0)
    # Where the drops are: the water alone, in white on black.
    backdrop = bpy.data.objects["Backdrop"]
    backdrop.hide_render = True
    original = mesh_obj.data.materials[0]
    white = bpy.data.materials.new("MaskWhite")
    white.use_nodes = True
    nodes = white.node_tree.nodes
    nodes.remove(nodes["Principled BSDF"])
    emission = nodes.new("ShaderNodeEmission")
    white.node_tree.links.new(emission.outputs[0], nodes["Material Output"].inputs["Surface"])
    mesh_obj.data.materials[0] = white
    mask = render(os.path.join(OUT, "mask.exr"), 0)[:, :, 0] > 0.5
    mesh_obj.data.materials[0] = original
    backdrop.hide_render = False
    near = mask.copy()  # the drops grown by two pixels: their edges are partly covered
    for axis in (0, 1):
        for shift in (-2, -1, 1, 2):
            near |= np.roll(mask, shift, axis=axis)
    outside = ~near
    check(mask.sum() >= 20 and outside.sum() >= 20,
          f"drops cover part of the frame ({mask.sum()} of {mask.size} pixels)")
    diff = lambda a, b, where: float(np.abs(a - b)[where].mean())
    noise_in, wet_in = diff(dry1, dry0, mask), diff(wet, dry0, mask)
    noise_out, wet_out = diff(dry1, dry0, outside), diff(wet, dry0, outside)
    print(f"inside the drops: wet-dry {wet_in:.4f}, dry-dry {noise_in:.4f}; "
          f"outside: wet-dry {wet_out:.5f}, dry-dry {noise_out:.5f}", flush=True)
    check(wet_in > 2 * noise_in + 1e-3, "inside the drops the render differs from the dry one "
          "by more than two dry renders differ")
    check(wet_out <= noise_out + 1e-4, "outside the drops the render matches the dry one")
    if IMAGE:
        scene = bpy.context.scene
        scene.render.resolution_x, scene.render.resolution_y = 640, 480
        scene.cycles.samples = 64
        scene.render.image_settings.file_format = "PNG"
        scene.render.filepath = IMAGE
        bpy.ops.render.render(write_still=True)


def main():
    shutil.rmtree(OUT, ignore_errors=True)  # no cache of an earlier run
    os.makedirs(OUT)
    install_addon()
    check_pane_geometry()
    bpy.ops.wm.save_as_mainfile(filepath=os.path.join(OUT, "rain.blend"))
    pane, n = build_scene()
    bake_and_import(pane)
    mesh_obj = check_import(pane, n)
    check_render(mesh_obj)
    print("PASS", flush=True)


try:
    main()
except SystemExit:
    raise
except Exception as e:  # a Blender API error must fail the test, not leave Blender running
    import traceback
    traceback.print_exc()
    fail(f"{type(e).__name__}: {e}")
sys.exit(0)
