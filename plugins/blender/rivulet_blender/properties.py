# The per-object settings the Rivulet panel edits (docs/blender.md "Panel"). The pane's size,
# tilt and wet side come from the object and the scene camera (pane.py), the frames from the scene.
import bpy

PRESETS = ["aged-window", "clean-glass", "coated-glass", "condensation", "dirty-glass",
           "rainforest", "windshield"]


class RivuletSettings(bpy.types.PropertyGroup):
    preset: bpy.props.EnumProperty(
        name="Preset", default="aged-window",
        items=[(p, p.replace("-", " ").title(), f"config/presets/{p}.yaml") for p in PRESETS])
    rain_mm_h: bpy.props.FloatProperty(
        name="Rain (mm/h)", default=30.0, min=0.0, max=1000.0,
        description="rain.rate_mm_h: rainfall through a horizontal surface")
    wind_m_s: bpy.props.FloatVectorProperty(
        name="Wind (m/s)", size=2, default=(0.0, 0.0), min=-200.0, max=200.0,
        description="wind.vector_m_s: air velocity along the pane (x right, y up)")
    seed: bpy.props.IntProperty(name="Seed", default=7, min=0)
    resolution: bpy.props.IntProperty(
        name="AOV width (px)", default=512, min=8, max=32768,
        description="AOV EXR width; the height follows the pane's aspect")
    voxel_mm: bpy.props.FloatProperty(
        name="Voxel (mm)", default=0.25, min=0.01, max=100.0, description="VDB voxel size")
    wet_face: bpy.props.EnumProperty(
        name="Wet face", default="FRONT",
        items=[("FRONT", "Front", "The side the face normal points to (+normal)"),
               ("BACK", "Back", "The side opposite the face normal")])
    glass_thickness_mm: bpy.props.FloatProperty(
        name="Glass (mm)", default=5.0, min=0.0, max=1000.0,
        description="pane.glass_thickness_mm, for the compositor's refraction")
    cache_dir: bpy.props.StringProperty(
        name="Cache", subtype="DIR_PATH", default="",
        description="Bake folder (empty: rivulet_cache/<object> beside the .blend)")
    last_cache: bpy.props.StringProperty(
        name="Last bake", default="", options={"HIDDEN"},
        description="The folder of the last bake (read by Import)")
