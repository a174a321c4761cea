# How the add-on runs a bake (docs/blender.md "Module or executable"): through the `rivulet`
# Python module when it imports into Blender's Python (Debian's Blender runs the system's Python
# 3.11, which the module is built for), else through the `rivulet` executable. Both are driven
# one frame at a time, so the modal operator can report progress and cancel between frames.
import os
import queue
import re
import shutil
import subprocess
import sys
import threading

from . import preferences


class BackendError(RuntimeError):
    pass


def import_module(module_dir=""):
    """The `rivulet` module, importing it from `module_dir` first when given; None if absent."""
    for folder in (module_dir, preferences.build_defaults().get("module_dir", "")):
        if folder and os.path.isdir(folder) and folder not in sys.path:
            sys.path.insert(0, folder)
    try:
        import rivulet
    except ImportError:
        return None
    return rivulet if hasattr(rivulet, "Simulation") else None


def find_executable(path=""):
    for candidate in (path, preferences.build_defaults().get("executable", "")):
        if candidate and os.path.isfile(candidate) and os.access(candidate, os.X_OK):
            return candidate
    return shutil.which("rivulet")


class ModuleRun:
    """A bake through the module: next_frame() simulates and writes one frame."""

    name = "module"

    def __init__(self, rivulet, job):
        self.rivulet = rivulet
        self.job = job
        try:
            self.sim = rivulet.Simulation(rivulet.Config(job.config_path))
        except rivulet.Error as e:
            raise BackendError(str(e)) from e
        self.todo = list(job.frames)

    def next_frame(self):
        """Simulates the next frame; returns it, or None when every frame is done."""
        if not self.todo:
            return None
        frame = self.todo.pop(0)
        try:
            self.sim.seek(frame)
            self.sim.write_aov(self.job.aov(frame), self.job.resolution,
                               command_line="rivulet Blender add-on")
            self.sim.write_vdb(self.job.vdb(frame), voxel_mm=self.job.voxel_mm,
                               command_line="rivulet Blender add-on")
        except self.rivulet.Error as e:
            raise BackendError(str(e)) from e
        return frame

    def cancel(self):
        self.todo = []


class ExecutableRun:
    """A bake through `rivulet sim`: its progress lines off a terminal
    ("rivulet sim: frame 1003 (3/12) 0.41 s PATH") report the frames."""

    name = "executable"
    _progress = re.compile(r"^rivulet sim: frame (-?\d+) \((\d+)/(\d+)\)")

    def __init__(self, executable, job):
        self.job = job
        w, h = job.resolution
        first, last = job.frames[0], job.frames[-1]
        self.command = [executable, "sim", "--config", job.config_path,
                        "--frames", f"{first}-{last}",
                        "--aov", os.path.join(job.folder, "aov.####.exr"),
                        "--resolution", f"{w}x{h}",
                        "--vdb", os.path.join(job.folder, "drops.####.vdb"),
                        "--voxel-mm", repr(job.voxel_mm)]
        self.process = subprocess.Popen(self.command, stdout=subprocess.DEVNULL,
                                        stderr=subprocess.PIPE, text=True)
        self.lines = queue.Queue()
        self.errors = []
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()

    def _read(self):
        for line in self.process.stderr:
            self.lines.put(line.rstrip("\n"))
        self.lines.put(None)

    def next_frame(self, block=True):
        """Waits for the next finished frame (or, unless `block`, returns -1 when none is
        finished yet); None at the end. Raises BackendError with rivulet's message on failure."""
        while True:
            try:
                line = self.lines.get(block=block, timeout=None if block else 0)
            except queue.Empty:
                return -1
            if line is None:
                if self.process.wait() != 0:
                    message = next((l for l in self.errors if "ERROR" in l), " ".join(self.errors))
                    raise BackendError(message or f"rivulet sim exited with {self.process.returncode}")
                return None
            m = self._progress.match(line)
            if m:
                return int(m.group(1))
            self.errors.append(line)

    def cancel(self):
        if self.process.poll() is None:
            self.process.terminate()
            self.process.wait()


def start(job, prefs=None):
    """Starts a bake of `job` with the preferred backend; a ModuleRun or an ExecutableRun."""
    choice = prefs.backend if prefs else "AUTO"
    if choice in ("AUTO", "MODULE"):
        rivulet = import_module(prefs.module_dir if prefs else "")
        if rivulet is not None:
            return ModuleRun(rivulet, job)
        if choice == "MODULE":
            raise BackendError("the rivulet Python module cannot be imported (set its folder in "
                               "the add-on's preferences)")
    exe = find_executable(prefs.executable if prefs else "")
    if exe is None:
        raise BackendError("neither the rivulet Python module nor a `rivulet` executable was "
                           "found (set one in the add-on's preferences, or put rivulet on PATH)")
    return ExecutableRun(exe, job)
