# The "Rivulet" panel in Properties > Object, on mesh objects: the settings of properties.py,
# what the pane reads as (size, tilt, wet side), the scene's frames, Bake and Import.
import bpy

from . import pane as pane_module


class RIVULET_PT_panel(bpy.types.Panel):
    bl_label = "Rivulet"
    bl_idname = "RIVULET_PT_panel"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "object"

    @classmethod
    def poll(cls, context):
        return context.object is not None and context.object.type == "MESH"

    def draw(self, context):
        layout = self.layout
        obj = context.object
        s = obj.rivulet
        scene = context.scene
        layout.prop(s, "preset")
        layout.prop(s, "rain_mm_h")
        layout.prop(s, "wind_m_s")
        layout.prop(s, "seed")
        layout.prop(s, "resolution")
        layout.prop(s, "voxel_mm")
        layout.prop(s, "wet_face", expand=True)
        layout.prop(s, "glass_thickness_mm")
        layout.prop(s, "cache_dir")
        camera = scene.camera.matrix_world.translation if scene.camera else None
        p = pane_module.pane_of(obj, s.wet_face, camera, s.glass_thickness_mm * 1e-3)
        box = layout.box()
        box.label(text=f"Pane {p.width_m:.3f} x {p.height_m:.3f} m, tilt {p.tilt_deg:.1f} deg, "
                       f"drops {p.drops_side}")
        box.label(text=f"Frames {scene.frame_start}-{scene.frame_end} (the scene's range)")
        row = layout.row()
        row.operator("rivulet.bake", icon="MOD_FLUIDSIM")
        row.operator("rivulet.import_cache", icon="IMPORT")
