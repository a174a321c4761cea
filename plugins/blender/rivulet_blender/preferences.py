# The add-on's preferences: where the `rivulet` Python module and executable are. Empty fields
# fall back to the build's defaults (defaults.json, written into the zip by the build), then to
# `import rivulet` from Blender's sys.path and `rivulet` on PATH.
import json
import os

import bpy

ADDON = __package__


def build_defaults():
    """{"module_dir": ..., "executable": ...} of the build that made the zip, or {}."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "defaults.json")
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


class RivuletPreferences(bpy.types.AddonPreferences):
    bl_idname = ADDON

    module_dir: bpy.props.StringProperty(
        name="Python module folder", subtype="DIR_PATH",
        description="Folder holding rivulet.cpython-*.so (empty: the build's, then sys.path)")
    executable: bpy.props.StringProperty(
        name="rivulet executable", subtype="FILE_PATH",
        description="Used when the module cannot be imported (empty: the build's, then PATH)")
    backend: bpy.props.EnumProperty(
        name="Run with", default="AUTO",
        items=[("AUTO", "Automatic", "The Python module when it imports, else the executable"),
               ("MODULE", "Python module", "import rivulet"),
               ("EXECUTABLE", "Executable", "Run `rivulet sim`")])

    def draw(self, context):
        layout = self.layout
        layout.prop(self, "backend")
        layout.prop(self, "module_dir")
        layout.prop(self, "executable")


def get(context=None):
    """The add-on's preferences (None when it is not registered as an add-on)."""
    context = context or bpy.context
    addon = context.preferences.addons.get(ADDON)
    return addon.preferences if addon else None
