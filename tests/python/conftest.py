# Shared set-up of the Python module's tests (docs/python.md): the built module first on
# sys.path, the built `rivulet` CLI to compare against, and small configs that simulate fast.
# ctest passes RIVULET_PYTHON_DIR, RIVULET_BINARY and RIVULET_SOURCE_DIR.
import os
import subprocess
import sys

import pytest

PYTHON_DIR = os.environ.get("RIVULET_PYTHON_DIR", "")
if PYTHON_DIR:
    sys.path.insert(0, PYTHON_DIR)

RIVULET = os.environ.get("RIVULET_BINARY", "rivulet")
SOURCE_DIR = os.environ.get(
    "RIVULET_SOURCE_DIR", os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))

# A small pane in heavy rain, wet from two seconds of preroll: about a hundred drops, some of
# them running and merging, in every frame.
SMALL_CONFIG = """extends: aged-window
seed: 7
rain: { rate_mm_h: 500 }
time: { preroll_s: 2 }
pane: { width_m: 0.08, height_m: 0.06 }
"""


def run_cli(*args, cwd=None):
    """Runs the built CLI; returns the CompletedProcess (text)."""
    return subprocess.run([RIVULET, *args], capture_output=True, text=True, cwd=cwd, timeout=600)


@pytest.fixture
def small_config(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text(SMALL_CONFIG)
    return str(path)
