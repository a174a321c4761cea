# Errors are exceptions of rivulet's small hierarchy with the messages the CLI prints; config
# errors carry the file, line and column of the value at fault.
import pytest
import rivulet

from conftest import run_cli


def cli_error(*args):
    r = run_cli(*args)
    assert r.returncode != 0
    line = r.stderr.splitlines()[0]
    assert line.startswith("rivulet ERROR: ")
    return line[len("rivulet ERROR: "):]


def test_unknown_key_has_the_cli_message_and_its_location(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("seed: 3\nsurface:\n  recieding_deg: 20\n")
    with pytest.raises(rivulet.ConfigError) as e:
        rivulet.Config(str(path))
    assert isinstance(e.value, rivulet.Error)
    assert str(e.value) == cli_error("sim", "--config", str(path), "--frames", "1")
    # the key sits on line 3, column 3
    assert (e.value.file, e.value.line, e.value.column) == (str(path), 3, 3)
    assert "did you mean 'surface.receding_deg'" in str(e.value)


def test_out_of_range_override_names_key_and_range(tmp_path, small_config):
    with pytest.raises(rivulet.ConfigError) as e:
        rivulet.Config(small_config, set=["pane.tilt_deg=200"])
    assert str(e.value) == cli_error("sim", "--config", small_config, "--set",
                                     "pane.tilt_deg=200", "--frames", "1")
    assert "pane.tilt_deg = 200 is out of range [0, 180]" in str(e.value)


def test_yaml_syntax_error_is_located():
    with pytest.raises(rivulet.ConfigError) as e:
        rivulet.Config.from_string("seed: 3\npane: { width_m: 0.2\n", name="inline.yaml")
    assert e.value.file == "inline.yaml" and e.value.line >= 2


def test_missing_aov_file_is_an_io_error(tmp_path):
    missing = str(tmp_path / "none.exr")
    with pytest.raises(rivulet.IoError) as e:
        rivulet.read_aov(missing)
    assert isinstance(e.value, OSError)
    assert missing in str(e.value)


def test_unknown_channel_and_bad_arguments_are_usage_errors(tmp_path, small_config):
    with pytest.raises(rivulet.UsageError, match="unknown channel 'mask.X'"):
        rivulet.read_aov(str(tmp_path / "a.exr"), channels=["mask.X"])
    sim = rivulet.Simulation(rivulet.Config(small_config))
    with pytest.raises(rivulet.UsageError, match="voxel_mm 0"):
        sim.write_vdb(str(tmp_path / "d.vdb"), voxel_mm=0)
    with pytest.raises(rivulet.UsageError, match="compression 'dwaa'|dwaa"):
        sim.write_aov(str(tmp_path / "a.exr"), compression="dwaa")
    with pytest.raises(rivulet.FrameError, match="seek"):
        sim.seek(-100)


def test_comp_errors_match_the_cli(tmp_path):
    plate = str(tmp_path / "missing.####.exr")
    args = dict(plate=plate, plate_colorspace="ACEScg", aov=str(tmp_path / "a.####.exr"),
                out=str(tmp_path / "o.####.exr"), frames="1")
    with pytest.raises(rivulet.Error) as e:
        rivulet.comp(**args)
    assert str(e.value) == cli_error("comp", "--plate", plate, "--plate-colorspace", "ACEScg",
                                     "--aov", args["aov"], "--out", args["out"], "--frames", "1")
    with pytest.raises(rivulet.UsageError, match="fog = 2 is out of range"):
        rivulet.comp(**args, fog=2)
    with pytest.raises(rivulet.UsageError, match="unknown keyword"):
        rivulet.comp(**args, fogg=0.5)
