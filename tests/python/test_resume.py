# Checkpoints: a simulation resumed from a checkpoint, or sought back through checkpoints,
# equals one that never stopped, bit for bit.
import numpy as np
import pytest
import rivulet


def test_resumed_equals_uninterrupted(tmp_path, small_config):
    config = rivulet.Config(small_config)
    straight = rivulet.Simulation(config)
    straight.seek(8)
    first = rivulet.Simulation(config)
    first.seek(4)
    first.save_checkpoint(str(tmp_path / "s.ckpt"))
    resumed = rivulet.Simulation.resume(config, str(tmp_path / "s.ckpt"))
    assert resumed.frame == 4
    resumed.seek(8)
    np.testing.assert_array_equal(resumed.drops(), straight.drops())
    assert resumed.stats() == straight.stats()


def test_seek_back_through_checkpoints_equals_forward(tmp_path, small_config):
    config = rivulet.Config(small_config)
    pattern = str(tmp_path / "state.####.ckpt")
    sim = rivulet.Simulation(config, checkpoints=pattern, checkpoint_every=2)
    sim.seek(7)
    assert sorted(p.name for p in tmp_path.glob("state.*")) == [
        "state.0002.ckpt", "state.0004.ckpt", "state.0006.ckpt"]
    assert sim.frame == 7
    sim.seek(5)  # from the checkpoint of frame 4
    assert sim.frame == 5
    fresh = rivulet.Simulation(config)
    fresh.seek(5)
    np.testing.assert_array_equal(sim.drops(), fresh.drops())


def test_resume_refuses_another_config(tmp_path, small_config):
    config = rivulet.Config(small_config)
    sim = rivulet.Simulation(config)
    sim.step(2)
    sim.save_checkpoint(str(tmp_path / "s.ckpt"))
    other = config.with_set(["seed=8"])
    assert other.hash != config.hash
    with pytest.raises(rivulet.ValueError) as e:
        rivulet.Simulation.resume(other, str(tmp_path / "s.ckpt"))
    assert config.hash in str(e.value) and other.hash in str(e.value)
