# Type stub of the `rivulet` extension module (plugins/python), for editors and type checkers.
# The API is documented in docs/python.md and in each function's docstring.
import builtins
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

Progress = Callable[[int, int, int], Any]
"""progress(done, total, frame), called after each frame of a long call."""

class Error(Exception):
    """Base of every error rivulet reports; str() is the CLI's message."""

class ConfigError(Error):
    """A config file or a set= override is wrong."""
    file: Optional[str]
    line: Optional[int]
    column: Optional[int]

class ValueError(Error, builtins.ValueError):  # type: ignore[misc]
    """A value is outside what is allowed."""

class FrameError(Error):
    """A frame list or pattern is malformed, or a frame is missing."""

class IoError(Error, OSError):
    """A file cannot be read or written, or is damaged."""

class ColorError(Error):
    """An unknown colour space, display or view, or a bad OCIO config."""

class UsageError(Error, builtins.ValueError):  # type: ignore[misc]
    """An argument is wrong."""

def version() -> str: ...
def set_threads(threads: int) -> None: ...

class Config:
    def __init__(self, path: str, set: Sequence[str] = ...) -> None: ...
    @staticmethod
    def from_string(yaml: str, set: Sequence[str] = ..., name: str = "<string>") -> "Config": ...
    def with_set(self, set: Sequence[str]) -> "Config": ...
    @property
    def path(self) -> str: ...
    @property
    def overrides(self) -> List[str]: ...
    @property
    def yaml(self) -> str: ...
    @property
    def hash(self) -> str: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def __getitem__(self, key: str) -> Any: ...
    @property
    def start_frame(self) -> int: ...
    @property
    def fps(self) -> float: ...
    @property
    def pane_size_m(self) -> Tuple[float, float]: ...

DropsArray = npt.NDArray[np.void]
"""Structured array: id u8, x_m, y_m, vx_m_s, vy_m_s, volume_ul f8, moving bool."""

class Simulation:
    def __init__(self, config: Config, *, checkpoints: str = "", checkpoint_every: int = 1) -> None: ...
    @staticmethod
    def resume(config: Config, checkpoint: str, *, checkpoints: str = "",
               checkpoint_every: int = 1) -> "Simulation": ...
    @property
    def config(self) -> Config: ...
    @property
    def checkpoints(self) -> Optional[str]: ...
    @property
    def frame(self) -> int: ...
    def step(self, frames: int = 1, *, progress: Optional[Progress] = None) -> int: ...
    def seek(self, frame: int, *, progress: Optional[Progress] = None) -> int: ...
    def save_checkpoint(self, path: str) -> None: ...
    def restore(self, path: str) -> None: ...
    def drops(self) -> DropsArray: ...
    def stats(self) -> Dict[str, float]: ...
    def aovs(self, resolution: Optional[Tuple[int, int]] = None) -> Dict[str, npt.NDArray[np.float32]]: ...
    def write_aov(self, path: str, resolution: Optional[Tuple[int, int]] = None, *,
                  compression: str = "zip", command_line: str = "rivulet (Python)") -> None: ...
    def write_vdb(self, path: str, *, voxel_mm: float = 0.25, velocity: bool = False,
                  points: bool = False, command_line: str = "rivulet (Python)") -> None: ...

class AovImage:
    channels: Dict[str, npt.NDArray[np.float32]]
    attributes: Dict[str, Any]
    width: int
    height: int
    def __getitem__(self, name: str) -> npt.NDArray[np.float32]: ...

def read_aov(path: str, channels: Optional[Sequence[str]] = None) -> AovImage: ...

def comp(plate: str, plate_colorspace: str, aov: str, out: str, *,
         frames: Union[int, str, None] = None, mode: str = "refract", vdb: str = "",
         out_colorspace: str = "", display: str = "", view: str = "", ocio: Optional[str] = None,
         layers: Sequence[str] = (), trails: int = 1, trail_alpha: float = 0.07,
         focal_mm: Optional[float] = None, filmback_mm: Optional[float] = None,
         fstop: Optional[float] = None, focus_m: Optional[float] = None,
         fit: Optional[str] = None, corner_pin: str = "", env: str = "", env_colorspace: str = "",
         drops_side: Optional[str] = None, glass_thickness_mm: Optional[float] = None,
         tint: Optional[Tuple[float, float, float]] = None, fog: float = 0.0,
         film_blur_px: float = 6.0, film_distort_px: float = 2.0, highlight: float = 4.0,
         max_bounces: int = 8, float: bool = False, no_clobber: bool = False,
         plate_layer: str = "", plate_view: str = "", missing_frames: str = "error",
         plate_depth: str = "", plate_distance_m: float = 10.0,
         command_line: str = "rivulet (Python)",
         progress: Optional[Progress] = None) -> List[Dict[str, Any]]: ...
