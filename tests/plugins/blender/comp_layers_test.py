# Headless test that Blender's compositor reads every layer of a `rivulet comp` EXR with the
# values oiiotool reads, run as
#   blender -b --factory-startup --python comp_layers_test.py -- OUT_DIR
# with `rivulet`, `oiiotool` and Debian's /usr/bin/python3 (OpenImageIO, numpy) on hand. It
# simulates two frames of drops running down a tilted pane, comps frame 2 over a gradient plate
# with every --layers option, loads the EXR as a multilayer image in an Image node, and renders
# each pass through a Composite node at the file's size: each must come out equal, pixel for
# pixel, to the file's channels as oiiotool reads them (Blender's pass channels R G B A are the
# layer's R G B A, or u v A for the motion layers; a 3-channel pass renders with A = 1). Blender's
# Cryptomatte node (image source) must find the `CryptoDrops` layer and give for "drop 1" the
# matte the file's (id, coverage) ranks hold for that name's hash in the manifest.
# Prints PASS, or FAIL: and a reason.
#
# The render size is set from the file: a multilayer image has no size in Blender until a node
# has read it, and a render of size 0 × 0 is clamped to 4 × 4, a crop of the frame's centre.
import os
import re
import shutil
import subprocess
import sys

import bpy

OUT = sys.argv[sys.argv.index("--") + 1]
# Each pass Blender shows, with the file's channels that make its R, G, B (and A).
PASSES = {
    "drops": ["drops.R", "drops.G", "drops.B", "drops.A"],
    "trails": ["trails.R", "trails.G", "trails.B", "trails.A"],
    "stmap": ["stmap.R", "stmap.G", "stmap.B"],
    "forward": ["forward.u", "forward.v", "forward.A"],
    "backward": ["backward.u", "backward.v", "backward.A"],
    "CryptoDrops00": [f"CryptoDrops00.{c}" for c in "RGBA"],
    "CryptoDrops01": [f"CryptoDrops01.{c}" for c in "RGBA"],
}
# Layers that hold something at frame 2 (so that a pass of zeros cannot pass for them).
NOT_EMPTY = ["drops", "trails", "stmap", "forward", "backward", "CryptoDrops00"]
CONFIG = """seed: 1
time: { fps: 24, substeps: 8 }
pane: { width_m: 0.1, height_m: 0.1, tilt_deg: 90 }
rain: { rate_mm_h: 0 }
environment: { humidity: 1.0 }
drops:
  - { x_m: 0.03, y_m: 0.07, volume_ul: 60 }
  - { x_m: 0.07, y_m: 0.05, volume_ul: 40 }
"""
# The matte of one Cryptomatte name from the file (Psyop's specification 1.2: the id is the
# name's MurmurHash3 from the manifest, its bits read as a float32; a pixel's matte is the sum
# of the coverages of its ranks with that id), written as a one-channel EXR.
MATTE_FROM_FILE = """
import json, sys
import numpy as np
import OpenImageIO as oiio
path, name, out = sys.argv[1:4]
image = oiio.ImageBuf(path)
spec = image.spec()
key = [a.name.split("/")[1] for a in spec.extra_attribs
       if a.name.endswith("/name") and a.value == "CryptoDrops"][0]
manifest = json.loads(spec.getattribute(f"cryptomatte/{key}/manifest"))
want = np.array([int(manifest[name], 16)], dtype=np.uint32).view(np.float32)[0]
pixels = image.get_pixels(oiio.FLOAT)
names = list(spec.channelnames)
matte = np.zeros(pixels.shape[:2], dtype=np.float32)
for rank in range(0, 8):
    layer, first = f"CryptoDrops{rank // 2:02d}", "RB"[rank % 2]
    if f"{layer}.{first}" not in names:
        continue
    ids = pixels[:, :, names.index(f"{layer}.{first}")]
    coverage = pixels[:, :, names.index(f"{layer}.{'GA'[rank % 2]}")]
    matte += np.where(ids == want, coverage, 0.0)
out_spec = oiio.ImageSpec(spec.width, spec.height, 1, oiio.FLOAT)
out_spec.channelnames = ("R",)
result = oiio.ImageBuf(out_spec)
result.set_pixels(oiio.ROI(), matte.reshape(spec.height, spec.width, 1))
result.write(out)
print(float(matte.max()))
"""


def fail(message):
    print("FAIL:", message, flush=True)
    sys.exit(1)


def run(*argv):
    r = subprocess.run(argv, cwd=OUT, capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"{' '.join(argv)}: {r.stdout}{r.stderr}")
    return r.stdout


def size_of(path):
    # The image's width and height as oiiotool reads them.
    m = re.search(r"(\d+) x\s+(\d+)", run("oiiotool", "--info", path))
    if not m:
        fail(f"oiiotool gives no size for {path}")
    return int(m.group(1)), int(m.group(2))


def max_of(path, channels):
    # oiiotool's largest absolute value over `channels` of `path`.
    out = run("oiiotool", path, "--ch", ",".join(channels), "--abs", "--printstats")
    for line in out.splitlines():
        if "Stats Max:" in line:
            return max(float(v) for v in line.split(":")[1].split()[: len(channels)])
    fail(f"no stats for {channels} of {path}: {out}")


def same_pixels(rendered, rendered_channels, comp, channels):
    # oiiotool's diff of Blender's render against the file's channels, renamed to match.
    names = ",".join(rendered_channels)
    r = subprocess.run(
        ["oiiotool", rendered, "--ch", names, comp, "--ch", ",".join(channels), "--chnames", names,
         "--fail", "1e-6", "--diff"], cwd=OUT, capture_output=True, text=True)
    return r.returncode == 0 and "PASS" in r.stdout, r.stdout + r.stderr


def new_tree(size):
    scene = bpy.context.scene
    scene.use_nodes = True
    tree = scene.node_tree
    for n in list(tree.nodes):
        tree.nodes.remove(n)
    scene.render.resolution_x, scene.render.resolution_y = size
    scene.render.resolution_percentage = 100
    scene.render.engine = "BLENDER_WORKBENCH"
    settings = scene.render.image_settings
    settings.file_format, settings.color_depth, settings.color_mode = "OPEN_EXR", "32", "RGBA"
    scene.view_settings.view_transform = "Standard"
    return tree


def render(tree, socket, path):
    composite = tree.nodes.new("CompositorNodeComposite")
    tree.links.new(socket, composite.inputs["Image"])
    bpy.context.scene.render.filepath = path
    bpy.ops.render.render(write_still=True)


def check_passes(image, comp, size):
    for name, channels in PASSES.items():
        tree = new_tree(size)
        node = tree.nodes.new("CompositorNodeImage")
        node.image = image
        outputs = {o.name: o for o in node.outputs}
        if name not in outputs:
            fail(f"Blender shows no '{name}' pass; it has {sorted(outputs)}")
        rendered = os.path.join(OUT, f"blender_{name}.exr")
        render(tree, outputs[name], rendered)
        if image.type != "MULTILAYER":  # known once the Image node has read it
            fail(f"Blender reads {comp} as {image.type}, not MULTILAYER")
        if name in NOT_EMPTY and max_of(comp, channels) == 0:
            fail(f"the comp's {name} layer is all zeros: nothing to compare")
        ok, report = same_pixels(rendered, list("RGBA")[: len(channels)], comp, channels)
        if not ok:
            fail(f"pass '{name}': Blender's pixels differ from the file's {channels}: {report}")
        print(f"pass '{name}': Blender's pixels equal oiiotool's {channels}", flush=True)


def check_cryptomatte(image, comp, size):
    tree = new_tree(size)
    node = tree.nodes.new("CompositorNodeCryptomatteV2")
    node.source, node.image, node.matte_id = "IMAGE", image, "drop 1"
    rendered = os.path.join(OUT, "blender_matte.exr")
    render(tree, node.outputs["Matte"], rendered)
    if node.layer_name != "CryptoDrops":
        fail(f"Blender's Cryptomatte node reads layer '{node.layer_name}', not CryptoDrops")
    want = os.path.join(OUT, "file_matte.exr")
    peak = float(run("/usr/bin/python3", "-c", MATTE_FROM_FILE, comp, "drop 1", want))
    if peak <= 0:
        fail("drop 1 covers no pixel of the comp: nothing to compare")
    ok, report = same_pixels(rendered, ["R"], want, ["R"])
    if not ok:
        fail(f"Blender's Cryptomatte matte of 'drop 1' differs from the file's: {report}")
    print("Cryptomatte 'drop 1': Blender's matte equals the file's ranks", flush=True)


def main():
    shutil.rmtree(OUT, ignore_errors=True)
    os.makedirs(OUT)
    with open(os.path.join(OUT, "c.yaml"), "w") as f:
        f.write(CONFIG)
    run("rivulet", "sim", "--config", "c.yaml", "--frames", "1-2", "--aov", "a.####.exr",
        "--resolution", "96x96", "-q")
    for frame in (1, 2):
        run("oiiotool", "--pattern", "fill:topleft=0.1,0.2,0.8:topright=0.9,0.2,0.1:"
            "bottomleft=0.2,0.9,0.3:bottomright=0.8,0.8,0.8", "96x96", "3",
            "-d", "half", "-o", f"plate.{frame:04d}.exr")
    run("rivulet", "comp", "--plate", "plate.####.exr", "--plate-colorspace", "ACEScg",
        "--aov", "a.####.exr", "--out", "comp.####.exr", "--frames", "2", "--trails", "2",
        "--layers", "drops,trails,stmap,motion,cryptomatte", "--float", "-q")
    comp = os.path.join(OUT, "comp.0002.exr")
    size = size_of(comp)
    image = bpy.data.images.load(comp)
    check_passes(image, comp, size)
    check_cryptomatte(image, comp, size)
    print("PASS", flush=True)


main()
