# A bake's cache folder (docs/blender.md "Cache"): the config the settings make, the output
# patterns, and the key that lets a rerun with the same settings reuse what is there.
import hashlib
import json
import os

import bpy

KEY_FILE = "bake.json"
AOV = "aov.####.exr"
VDB = "drops.####.vdb"


def frame_path(folder, pattern, frame):
    return os.path.join(folder, pattern.replace("####", f"{frame:04d}"))


def folder_of(obj):
    """The cache folder of `obj`: its setting, else rivulet_cache/<object> beside the .blend (the
    temporary folder for an unsaved file)."""
    settings = obj.rivulet
    if settings.cache_dir:
        return bpy.path.abspath(settings.cache_dir)
    base = os.path.dirname(bpy.data.filepath) if bpy.data.filepath else bpy.app.tempdir
    return os.path.join(base, "rivulet_cache", bpy.path.clean_name(obj.name))


def config_yaml(settings, pane, scene):
    """The rivulet config of the panel's settings and the pane (flow-style YAML)."""
    fps = scene.render.fps / scene.render.fps_base
    return "\n".join([
        f"extends: {settings.preset}",
        f"seed: {settings.seed}",
        f"time: {{ fps: {fps!r}, start_frame: {scene.frame_start} }}",
        f"pane: {{ width_m: {pane.width_m!r}, height_m: {pane.height_m!r}, "
        f"tilt_deg: {pane.tilt_deg!r}, drops_side: {pane.drops_side}, "
        f"glass_thickness_mm: {settings.glass_thickness_mm!r} }}",
        f"rain: {{ rate_mm_h: {settings.rain_mm_h!r} }}",
        # still air: the rain falls straight down onto the scene's pane, whatever breeze the
        # preset sets for its own window (its air velocity is in that window's camera frame)
        f"wind: {{ vector_m_s: [{settings.wind_m_s[0]!r}, {settings.wind_m_s[1]!r}], "
        "air_m_s: [0.0, 0.0, 0.0] }",
        "",
    ])


class BakeJob:
    """What one bake makes: config text, frames, resolution, voxel size, paths."""

    def __init__(self, folder, yaml, frames, resolution, voxel_mm):
        self.folder = folder
        self.yaml = yaml
        self.frames = list(frames)
        self.resolution = resolution  # (width, height)
        self.voxel_mm = voxel_mm
        self.config_path = os.path.join(folder, "config.yaml")

    def key(self):
        text = json.dumps([self.yaml, self.frames[0], self.frames[-1], self.resolution,
                           self.voxel_mm])
        return hashlib.sha256(text.encode()).hexdigest()

    def aov(self, frame):
        return frame_path(self.folder, AOV, frame)

    def vdb(self, frame):
        return frame_path(self.folder, VDB, frame)

    def is_cached(self):
        """True when the folder holds every frame of a bake with these very settings."""
        try:
            with open(os.path.join(self.folder, KEY_FILE)) as f:
                if json.load(f).get("key") != self.key():
                    return False
        except (OSError, ValueError):
            return False
        return all(os.path.exists(self.aov(f)) and os.path.exists(self.vdb(f)) for f in self.frames)

    def prepare(self):
        """Makes the folder, writes the config and forgets an earlier bake's key."""
        os.makedirs(self.folder, exist_ok=True)
        try:
            os.remove(os.path.join(self.folder, KEY_FILE))
        except FileNotFoundError:
            pass
        with open(self.config_path, "w") as f:
            f.write(self.yaml)

    def finish(self):
        with open(os.path.join(self.folder, KEY_FILE), "w") as f:
            json.dump({"key": self.key(), "frames": [self.frames[0], self.frames[-1]]}, f)


def job_of(obj, scene):
    """The BakeJob of `obj`'s settings in `scene` (pane from pane.py)."""
    from . import pane as pane_module
    settings = obj.rivulet
    camera = scene.camera.matrix_world.translation if scene.camera else None
    p = pane_module.pane_of(obj, settings.wet_face, camera, settings.glass_thickness_mm * 1e-3)
    width = settings.resolution
    height = max(1, round(width * p.height_m / p.width_m))
    frames = range(scene.frame_start, scene.frame_end + 1)
    return BakeJob(folder_of(obj), config_yaml(settings, p, scene), frames, (width, height),
                   settings.voxel_mm), p
