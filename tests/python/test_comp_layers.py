# rivulet.comp(layers=...) offers every layer `rivulet comp --layers` does, motion and
# cryptomatte included (docs/python.md "Compositing", docs/comp.md "Motion", "Per-drop IDs"):
# the file equals the CLI's pixel for pixel, the motion layers hold the sliding drop's velocity
# over one frame in plate pixels, and the Cryptomatte manifest names the sim's drops, each with
# the specification's hash of its name. A name that is no layer is refused with the valid ones.
import json
import struct

import numpy as np
import OpenImageIO as oiio
import pytest
import rivulet

from conftest import run_cli
from test_docs_example import write_plate

LAYERS = ["drops", "trails", "stmap", "motion", "cryptomatte"]
# One 60 uL drop sliding down a still, vertical 0.1 m pane that fills a 128 x 128 plate.
CONFIG = """seed: 3
time: { fps: 24, substeps: 8 }
pane: { width_m: 0.1, height_m: 0.1, tilt_deg: 90 }
rain: { rate_mm_h: 0 }
environment: { humidity: 1.0 }
drops:
  - { x_m: 0.05, y_m: 0.08, volume_ul: 60 }
"""
PIXELS_PER_M = 128 / 0.1


def mm3(data, seed=0):
    # MurmurHash3_x86_32, as the Cryptomatte specification hashes names.
    m = 0xffffffff
    h, n = seed, len(data)
    rot = lambda x, r: ((x << r) | (x >> (32 - r))) & m  # noqa: E731

    def mix(k):
        return (rot((k * 0xcc9e2d51) & m, 15) * 0x1b873593) & m
    for i in range(0, n - n % 4, 4):
        h = (rot(h ^ mix(int.from_bytes(data[i:i + 4], "little")), 13) * 5 + 0xe6546b64) & m
    if n % 4:
        h ^= mix(int.from_bytes(data[n - n % 4:], "little"))
    h ^= n
    for s, c in ((16, 0x85ebca6b), (13, 0xc2b2ae35)):
        h = ((h ^ (h >> s)) * c) & m
    return h ^ (h >> 16)


def crypto_hex(name):
    # The specification's id bits: the hash, with bit 23 flipped for exponents 0 and 255.
    h = mm3(name.encode())
    return f"{h ^ (1 << 23) if ((h >> 23) & 255) in (0, 255) else h:08x}"


def channels(path):
    buf = oiio.ImageBuf(str(path))
    assert not buf.has_error, buf.geterror()
    pixels = buf.get_pixels(oiio.FLOAT)
    return buf.spec(), {n: pixels[:, :, i] for i, n in enumerate(buf.spec().channelnames)}


@pytest.fixture
def scene(tmp_path):
    sim = rivulet.Simulation(rivulet.Config.from_string(CONFIG))
    for frame in (1, 2):
        sim.seek(frame)
        sim.write_aov(str(tmp_path / f"a.{frame:04d}.exr"), (128, 128))
    write_plate(tmp_path / "plate.exr", 128, 128)
    return tmp_path, sim.drops()


def test_motion_and_cryptomatte_layers(scene):
    tmp_path, drops = scene
    plate, aov = str(tmp_path / "plate.exr"), str(tmp_path / "a.####.exr")
    r = run_cli("-q", "comp", "--plate", plate, "--plate-colorspace", "ACEScg", "--aov", aov,
                "--out", str(tmp_path / "cli.####.exr"), "--frames", "2",
                "--layers", ",".join(LAYERS))
    assert r.returncode == 0, r.stderr
    rivulet.comp(plate, "ACEScg", aov, str(tmp_path / "py.####.exr"), frames=2, layers=LAYERS)
    spec, py = channels(tmp_path / "py.0002.exr")
    _, cli = channels(tmp_path / "cli.0002.exr")
    assert sorted(py) == sorted(cli)
    for name in ("forward.u", "forward.v", "forward.A", "backward.u", "backward.v",
                 "backward.A", "CryptoDrops00.R", "CryptoDrops00.G", "CryptoDrops01.A"):
        assert name in py, sorted(py)
    for name in cli:
        np.testing.assert_array_equal(py[name], cli[name], err_msg=name)

    # Motion: the sliding drop's velocity over one frame (1/24 s) in plate pixels, v up.
    sliding = drops[drops["moving"]]
    assert len(sliding) == 1, drops
    u_px = sliding["vx_m_s"][0] / 24 * PIXELS_PER_M
    v_px = sliding["vy_m_s"][0] / 24 * PIXELS_PER_M
    assert v_px < -5
    tolerance = 0.005 * np.hypot(u_px, v_px)  # the AOVs' half floats
    assert py["forward.u"].max() == pytest.approx(u_px, abs=tolerance)
    assert py["forward.v"].min() == pytest.approx(v_px, abs=tolerance)
    np.testing.assert_array_equal(py["backward.u"], -py["forward.u"])
    np.testing.assert_array_equal(py["backward.v"], -py["forward.v"])

    # Cryptomatte: the manifest names every drop of the sim, each with its name's hash, and
    # the first rank's ids are those hashes (as float32 bits) where a drop covers the pixel.
    key = next(a.name.split("/")[1] for a in spec.extra_attribs
               if a.name.endswith("/name") and a.value == "CryptoDrops")
    manifest = json.loads(spec.getattribute(f"cryptomatte/{key}/manifest"))
    assert sorted(manifest) == sorted(f"drop {i}" for i in drops["id"])
    for name, bits in manifest.items():
        assert bits == crypto_hex(name), name
    ids = {struct.unpack("<I", struct.pack("<f", v))[0]
           for v in np.unique(py["CryptoDrops00.R"][py["CryptoDrops00.G"] > 0])}
    assert ids and ids <= {int(b, 16) for b in manifest.values()}
    assert py["CryptoDrops00.G"].max() == pytest.approx(1.0)


def test_unknown_layer_names_the_valid_ones(scene):
    tmp_path, _ = scene
    with pytest.raises(rivulet.UsageError, match=r"layers: unknown layer 'vectors' \(valid: "
                       r"drops, trails, stmap, motion, cryptomatte\)"):
        rivulet.comp(str(tmp_path / "plate.exr"), "ACEScg", str(tmp_path / "a.####.exr"),
                     str(tmp_path / "o.####.exr"), frames=2, layers=["drops", "vectors"])
