# The pipeline script of docs/python.md runs as written (with its shot.yaml, over a plate made
# here), and what it prints and writes is what the module and the files say independently.
import os
import re
import subprocess
import sys

import numpy as np
import OpenImageIO as oiio

from conftest import PYTHON_DIR, SOURCE_DIR

DOC = os.path.join(SOURCE_DIR, "docs", "python.md")


def block_after(text, marker):
    m = re.search(re.escape(marker) + r"\s*```\w*\n(.*?)```", text, re.S)
    assert m, f"docs/python.md has no code block after {marker}"
    return m.group(1)


def write_plate(path, width=240, height=160):
    """A smooth ACEScg gradient with a few bars (scene-linear float RGB)."""
    y, x = np.mgrid[0:height, 0:width].astype(np.float32)
    rgb = np.stack([x / width, y / height, 0.2 + 0.6 * ((x // 20) % 2)], axis=-1)
    out = oiio.ImageOutput.create(str(path))
    out.open(str(path), oiio.ImageSpec(width, height, 3, "half"))
    out.write_image(rgb.astype(np.float32))
    out.close()


def test_pipeline_example_runs(tmp_path):
    text = open(DOC).read()
    (tmp_path / "shot.yaml").write_text(block_after(text, "<!-- example-config: shot.yaml -->"))
    (tmp_path / "pipeline.py").write_text(block_after(text, "<!-- example: pipeline -->"))
    write_plate(tmp_path / "plate.exr")
    env = dict(os.environ, PYTHONPATH=PYTHON_DIR)
    r = subprocess.run([sys.executable, "pipeline.py"], cwd=tmp_path, env=env,
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    for frame in range(1, 5):
        assert (tmp_path / "comp" / f"wet.{frame:04d}.exr").exists()
        assert (tmp_path / "cache" / f"drops.{frame:04d}.vdb").exists()
    assert sorted(p.name for p in (tmp_path / "cache").glob("state.*")) == [
        "state.0002.ckpt", "state.0004.ckpt"]
    assert "comp 4/4" in r.stdout

    # the drop counts it printed are those of an independent run of the same config
    sys.path.insert(0, PYTHON_DIR)
    import rivulet
    config = rivulet.Config(str(tmp_path / "shot.yaml"), set=["seed=11", "rain.rate_mm_h=40"])
    sim = rivulet.Simulation(config)
    printed = [int(n) for n in re.findall(r"frame \d: (\d+) drops", r.stdout)]
    expected = []
    for frame in range(1, 5):
        sim.seek(frame)
        expected.append(len(sim.drops()))
    assert printed == expected and expected[-1] > 0
