# Long calls release the GIL (another Python thread keeps running while one thread simulates),
# report progress between frames, and stop cleanly on Ctrl-C (KeyboardInterrupt after a whole
# frame, the simulation still usable and still deterministic).
import os
import signal
import sys
import threading
import time

import numpy as np
import pytest
import rivulet

# Enough frames of heavy rain that one seek() call lasts a good while.
BUSY = ["rain.rate_mm_h=200", "pane.width_m=0.3", "pane.height_m=0.3"]


def test_another_thread_runs_while_one_simulates(small_config):
    sim = rivulet.Simulation(rivulet.Config(small_config, set=BUSY))
    inside = threading.Event()
    done = threading.Event()
    ticks_inside = []

    def worker():
        inside.set()
        sim.seek(150)
        done.set()

    old = sys.getswitchinterval()
    # With a long switch interval, a thread that kept the GIL would starve the main thread for
    # the whole call: the main thread only runs while the worker has released the GIL.
    sys.setswitchinterval(30)
    try:
        t = threading.Thread(target=worker)
        t.start()
        inside.wait()
        while not done.is_set():
            ticks_inside.append(time.monotonic())
            time.sleep(0.001)
        t.join()
    finally:
        sys.setswitchinterval(old)
    assert sim.frame == 150
    assert len(ticks_inside) >= 5, "the main thread did not run while the worker simulated"


def test_progress_reports_each_frame(small_config):
    sim = rivulet.Simulation(rivulet.Config(small_config, set=["time.preroll_s=0"]))
    calls = []
    sim.seek(4, progress=lambda done, total, frame: calls.append((done, total, frame)))
    assert calls == [(1, 4, 1), (2, 4, 2), (3, 4, 3), (4, 4, 4)]
    calls.clear()
    sim.step(2, progress=lambda *a: calls.append(a))
    assert calls == [(1, 2, 5), (2, 2, 6)]


def test_ctrl_c_stops_after_a_whole_frame(small_config):
    config = rivulet.Config(small_config, set=["time.preroll_s=0"])
    sim = rivulet.Simulation(config)

    def interrupt_at_3(done, total, frame):
        if frame == 3:
            os.kill(os.getpid(), signal.SIGINT)

    with pytest.raises(KeyboardInterrupt):
        sim.seek(10, progress=interrupt_at_3)
    # Python handles the signal as soon as the callback returns to its bytecode: frame 3 is the
    # last one done, and nothing after it was started
    assert sim.frame == 3
    sim.seek(6)
    straight = rivulet.Simulation(config)
    straight.seek(6)
    np.testing.assert_array_equal(sim.drops(), straight.drops())


def test_a_raising_progress_callback_stops_the_call(small_config):
    sim = rivulet.Simulation(rivulet.Config(small_config, set=["time.preroll_s=0"]))

    def stop(done, total, frame):
        raise RuntimeError(f"stop at {frame}")

    with pytest.raises(RuntimeError, match="stop at 1"):
        sim.step(5, progress=stop)
    assert sim.frame == 1
