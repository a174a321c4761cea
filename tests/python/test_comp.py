# rivulet.comp renders what `rivulet comp` renders for the same options: the output EXRs are
# identical pixel for pixel (read with OpenImageIO), for one frame and for a range.
import numpy as np
import OpenImageIO as oiio
import rivulet

from conftest import run_cli
from test_docs_example import write_plate


def pixels(path):
    buf = oiio.ImageBuf(str(path))
    assert not buf.has_error, buf.geterror()
    return buf.get_pixels(oiio.FLOAT)


def test_comp_equals_cli(tmp_path):
    config = rivulet.Config.from_string(
        "extends: aged-window\nseed: 5\npane: { width_m: 0.06, height_m: 0.04 }\n"
        "rain: { rate_mm_h: 80 }\n")
    sim = rivulet.Simulation(config)
    for frame in (1, 2, 3):
        sim.seek(frame)
        sim.write_aov(str(tmp_path / f"a.{frame:04d}.exr"), (120, 80))
    write_plate(tmp_path / "plate.exr", 120, 80)
    common = ["--plate", str(tmp_path / "plate.exr"), "--plate-colorspace", "ACEScg",
              "--aov", str(tmp_path / "a.####.exr"), "--trails", "2", "--fog", "0.2",
              "--layers", "drops,stmap"]
    r = run_cli("-q", "comp", *common, "--out", str(tmp_path / "cli.####.exr"), "--frames", "1-3")
    assert r.returncode == 0, r.stderr
    seen = []
    reports = rivulet.comp(str(tmp_path / "plate.exr"), "ACEScg", str(tmp_path / "a.####.exr"),
                           str(tmp_path / "py.####.exr"), frames="1-3", trails=2, fog=0.2,
                           layers=["drops", "stmap"], progress=lambda *a: seen.append(a))
    assert [r["frame"] for r in reports] == [1, 2, 3]
    assert seen == [(1, 3, 1), (2, 3, 2), (3, 3, 3)]
    assert reports[-1]["wet_pixels"] > 0
    for frame in (1, 2, 3):
        cli = pixels(tmp_path / f"cli.{frame:04d}.exr")
        ours = pixels(tmp_path / f"py.{frame:04d}.exr")
        np.testing.assert_array_equal(ours, cli)
    one = rivulet.comp(str(tmp_path / "plate.exr"), "ACEScg", str(tmp_path / "a.####.exr"),
                       str(tmp_path / "one.####.exr"), frames=3, trails=2, fog=0.2,
                       layers=["drops", "stmap"])
    assert len(one) == 1
    np.testing.assert_array_equal(pixels(tmp_path / "one.0003.exr"),
                                  pixels(tmp_path / "cli.0003.exr"))
