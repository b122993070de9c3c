"""softjump: pneumatic soft robots simulated in MuJoCo."""

import os as _os

__version__ = "0.1.0"


def _headless_gl_default() -> None:
    """Pick MuJoCo's EGL backend when no display exists and the user chose none.

    MuJoCo reads MUJOCO_GL once, when `mujoco` is first imported, so this runs on importing
    softjump, before any of its modules imports mujoco (renders then work on a headless CPU).
    """
    if "MUJOCO_GL" in _os.environ:
        return
    if _os.environ.get("DISPLAY") or _os.environ.get("WAYLAND_DISPLAY"):
        return
    _os.environ["MUJOCO_GL"] = "egl"


_headless_gl_default()
