# The rivulet Blender add-on (docs/blender.md): rain on a plane object. A "Rivulet" panel in the
# object properties; Bake (bpy.ops.rivulet.bake) simulates into a cache folder beside the .blend
# through the `rivulet` Python module or, where that cannot be imported, the `rivulet`
# executable; Import (bpy.ops.rivulet.import_cache) brings back the VDB sequence as a Volume, a
# water mesh on the pane, its material and a compositor setup for the AOVs.
bl_info = {
    "name": "Rivulet",
    "author": "rivulet",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "Properties > Object > Rivulet",
    "description": "Rain on glass: simulate droplets on a plane, import them as VDB volume and mesh",
    "category": "Physics",
}

if "bpy" in locals():  # reloaded by Blender (F3 > Reload Scripts)
    import importlib
    for _m in (preferences, properties, pane, backend, cache, bake, importer, panel):  # noqa: F821
        importlib.reload(_m)
else:
    from . import preferences, properties, pane, backend, cache, bake, importer, panel

import bpy  # noqa: E402

_classes = (
    preferences.RivuletPreferences,
    properties.RivuletSettings,
    bake.RIVULET_OT_bake,
    importer.RIVULET_OT_import_cache,
    panel.RIVULET_PT_panel,
)


def register():
    for cls in _classes:
        bpy.utils.register_class(cls)
    bpy.types.Object.rivulet = bpy.props.PointerProperty(type=properties.RivuletSettings)


def unregister():
    del bpy.types.Object.rivulet
    for cls in reversed(_classes):
        bpy.utils.unregister_class(cls)
