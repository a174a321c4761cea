# The module's simulation against the CLI's outputs for the same config: drops equal
# `rivulet sim --points` frame by frame (ids and flags exactly, numbers to the CSV's nine
# decimals), and AOVs equal `rivulet sim --aov` (read back with OpenImageIO, not with rivulet).
import math
import csv

import numpy as np
import OpenImageIO as oiio
import pytest
import rivulet

from conftest import run_cli

FRAMES = range(1, 7)


def read_points(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_drops_equal_cli_points_frame_by_frame(tmp_path, small_config):
    r = run_cli("-q", "sim", "--config", small_config, "--frames", "1-6",
                "--points", str(tmp_path / "p.####.csv"))
    assert r.returncode == 0, r.stderr
    sim = rivulet.Simulation(rivulet.Config(small_config))
    seen_drops = seen_moving = 0
    for frame in FRAMES:
        assert sim.seek(frame) == frame
        drops = sim.drops()
        rows = read_points(tmp_path / f"p.{frame:04d}.csv")
        assert len(drops) == len(rows), f"frame {frame}"
        seen_drops += len(rows)
        seen_moving += int(drops["moving"].sum())
        assert [int(r["id"]) for r in rows] == drops["id"].tolist()
        assert [r["moving"] == "1" for r in rows] == drops["moving"].tolist()
        for column in ("x_m", "y_m", "vx_m_s", "vy_m_s", "volume_ul"):
            ours = [f"{v:.9f}" for v in drops[column]]
            assert ours == [r[column] for r in rows], f"frame {frame} column {column}"
    assert seen_drops > 300 and seen_moving > 20, "too few drops for the comparison to mean much"


def test_drops_dtype_has_the_points_columns(small_config):
    sim = rivulet.Simulation(rivulet.Config(small_config))
    sim.step(2)
    d = sim.drops()
    assert d.dtype.names == ("id", "x_m", "y_m", "vx_m_s", "vy_m_s", "volume_ul", "moving")
    assert d.dtype["id"] == np.uint64 and d.dtype["moving"] == np.bool_
    # the drops hold the water the stats report (uL), independently summed
    assert np.isclose(d["volume_ul"].sum(), sim.stats()["drops_ul"], rtol=1e-12)


def read_exr_channels(path):
    """Channel name -> float32 array (height, width), through OpenImageIO."""
    inp = oiio.ImageInput.open(str(path))
    assert inp, oiio.geterror()
    spec = inp.spec()
    pixels = inp.read_image(format="float")
    inp.close()
    return {name: pixels[:, :, i] for i, name in enumerate(spec.channelnames)}


def test_aovs_equal_cli_exrs(tmp_path, small_config):
    r = run_cli("-q", "sim", "--config", small_config, "--frames", "1-4",
                "--aov", str(tmp_path / "a.####.exr"), "--resolution", "96x72")
    assert r.returncode == 0, r.stderr
    sim = rivulet.Simulation(rivulet.Config(small_config))
    for frame in (2, 4):
        sim.seek(frame)
        cli = read_exr_channels(tmp_path / f"a.{frame:04d}.exr")
        ours_path = tmp_path / f"py.{frame:04d}.exr"
        sim.write_aov(str(ours_path), (96, 72))
        written = read_exr_channels(ours_path)
        arrays = sim.aovs((96, 72))
        assert sorted(arrays) == sorted(cli)
        assert cli["mask.Y"].max() > 0.5, "some water must show"
        for name, plane in cli.items():
            np.testing.assert_array_equal(written[name], plane, err_msg=name)
            # the arrays are float; the EXR stores all but thickness, mass and id as half
            stored = arrays[name] if name in ("thickness.Y", "mass.Y", "id.Y") else \
                arrays[name].astype(np.float16).astype(np.float32)
            np.testing.assert_array_equal(stored, plane, err_msg=name)


def test_read_aov_returns_arrays_and_attributes(tmp_path, small_config):
    config = rivulet.Config(small_config)
    sim = rivulet.Simulation(config)
    sim.seek(3)
    sim.write_aov(str(tmp_path / "a.exr"), (80, 60))
    image = rivulet.read_aov(str(tmp_path / "a.exr"))
    assert (image.width, image.height) == (80, 60)
    attrs = image.attributes
    assert attrs["rivulet/frame"] == 3
    assert attrs["rivulet/paneSize"] == pytest.approx((0.08, 0.06))
    assert attrs["rivulet/configHash"] == config.hash
    assert attrs["rivulet/dropsSide"] == "far"
    np.testing.assert_array_equal(image["thickness.Y"], sim.aovs((80, 60))["thickness.Y"])
    only = rivulet.read_aov(str(tmp_path / "a.exr"), channels=["mask.Y"])
    assert list(only.channels) == ["mask.Y"]


def test_write_vdb_has_the_droplets_level_set(tmp_path, small_config):
    import pyopenvdb as vdb
    sim = rivulet.Simulation(rivulet.Config(small_config))
    sim.seek(3)
    sim.write_vdb(str(tmp_path / "d.vdb"), voxel_mm=0.5)
    grid = vdb.read(str(tmp_path / "d.vdb"), "droplets")
    assert grid.gridClass == vdb.GridClass.LEVEL_SET
    assert grid.transform.voxelSize()[0] == pytest.approx(0.5e-3)
    # the caps hang from the far face, z = -glass thickness (5 mm), away from the camera: the
    # band's voxels lie between a cap's height (< 5 mm) below it and 3 voxels above it
    lo, hi = (grid.transform.indexToWorld(c) for c in grid.evalActiveVoxelBoundingBox())
    assert -0.005 - 0.005 < lo[2] < -0.005 and -0.005 < hi[2] <= -0.005 + 3.5 * 0.5e-3
    # across the pane the band reaches no further than the widest cap could: a spherical cap of
    # volume V at the preset's receding angle of at least 15 degrees has a base radius below
    # (3 V / (pi f))^(1/3), f = (2 - 3 cos t + cos^3 t) / sin^3 t = 0.196 at 15 degrees
    drops = sim.drops()
    reach = (3 * drops["volume_ul"] * 1e-9 / (math.pi * 0.196)) ** (1 / 3)
    band = 3.5 * 0.5e-3
    assert (drops["x_m"] - reach).min() - band <= lo[0]
    assert hi[0] <= (drops["x_m"] + reach).max() + band
