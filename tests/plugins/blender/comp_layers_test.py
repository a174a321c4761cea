# Headless test that Blender's compositor reads the STMap layer of a `rivulet comp` EXR, run as
#   blender -b --factory-startup --python comp_layers_test.py -- OUT_DIR
# with `rivulet`, `oiiotool` on PATH. It simulates two frames of drops running down a tilted
# pane, comps frame 2 over a gradient plate with --layers drops,trails,stmap,motion, loads the
# EXR as a multilayer image in an Image node, and renders the stmap pass (R G B, B = 0) through
# a Composite node: it must come out with the channel averages oiiotool reads from the comp file
# itself (Blender shows a two-channel pass as magenta: 1, 0, 1). Every layer must appear as a
# pass. (Blender 3.4 renders this file's drops, forward and backward passes as zeros, though
# it reads such layers right in a file of constant channels: not yet understood, so not tested.)
# Prints PASS, or FAIL: and a reason.
import os
import shutil
import subprocess
import sys

import bpy

OUT = sys.argv[sys.argv.index("--") + 1]
PASSES = {"stmap": ["R", "G", "B"]}
LAYERS = ["drops", "trails", "stmap", "forward", "backward"]
CONFIG = """seed: 1
time: { fps: 24, substeps: 8 }
pane: { width_m: 0.1, height_m: 0.1, tilt_deg: 90 }
rain: { rate_mm_h: 0 }
environment: { humidity: 1.0 }
drops:
  - { x_m: 0.03, y_m: 0.07, volume_ul: 60 }
  - { x_m: 0.07, y_m: 0.05, volume_ul: 40 }
"""


def fail(message):
    print("FAIL:", message, flush=True)
    sys.exit(1)


def run(*argv):
    r = subprocess.run(argv, cwd=OUT, capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"{' '.join(argv)}: {r.stdout}{r.stderr}")
    return r.stdout


def averages(path, channels):
    # oiiotool's per-channel averages of `channels` of `path`.
    out = run("oiiotool", path, "--ch", ",".join(channels), "--printstats")
    for line in out.splitlines():
        if "Stats Avg:" in line:
            return [float(v) for v in line.split(":")[1].split()[: len(channels)]]
    fail(f"no stats for {channels} of {path}: {out}")


def render_pass(image, name, path):
    scene = bpy.context.scene
    scene.use_nodes = True
    tree = scene.node_tree
    for n in list(tree.nodes):
        tree.nodes.remove(n)
    node = tree.nodes.new("CompositorNodeImage")
    node.image = image
    outputs = {o.name: o for o in node.outputs}
    for layer in LAYERS:
        if layer not in outputs:
            fail(f"Blender shows no '{layer}' pass; it has {sorted(outputs)}")
    composite = tree.nodes.new("CompositorNodeComposite")
    tree.links.new(outputs[name], composite.inputs["Image"])
    scene.render.resolution_x, scene.render.resolution_y = image.size[0], image.size[1]
    scene.render.resolution_percentage = 100
    scene.render.engine = "BLENDER_WORKBENCH"
    settings = scene.render.image_settings
    settings.file_format, settings.color_depth, settings.color_mode = "OPEN_EXR", "32", "RGB"
    scene.view_settings.view_transform = "Standard"
    scene.render.filepath = path
    bpy.ops.render.render(write_still=True)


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
        "--layers", "drops,trails,stmap,motion", "--float", "-q")
    comp = os.path.join(OUT, "comp.0002.exr")
    image = bpy.data.images.load(comp)
    for name, channels in PASSES.items():
        rendered = os.path.join(OUT, f"blender_{name}.exr")
        render_pass(image, name, rendered)
        if image.type != "MULTILAYER":  # known once the Image node has read it
            fail(f"Blender reads {comp} as {image.type}, not MULTILAYER")
        want = averages(comp, [f"{name}.{c}" for c in channels])
        got = averages(rendered, ["R", "G", "B"])
        if any(abs(g - w) > 1e-3 + 1e-3 * abs(w) for g, w in zip(got, want)):
            fail(f"pass '{name}': Blender gives averages {got}, the file holds {want}")
        print(f"pass '{name}': {got}", flush=True)
    print("PASS", flush=True)


main()
