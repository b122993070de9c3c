"""Where the package's data lives: the one place every model, task and calibration path comes from.

In the repository `models/` and `tasks/` sit beside `softjump/`; the wheel ships them inside the
package as `softjump/models` and `softjump/tasks`. Nothing here looks at the current directory.
"""

from __future__ import annotations

import importlib.resources
from pathlib import Path

_PACKAGE_DIR = Path(str(importlib.resources.files("softjump")))


def _data_dir(name: str) -> Path:
    for candidate in (_PACKAGE_DIR / name, _PACKAGE_DIR.parent / name):
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError(f"softjump data folder {name!r} not found beside {_PACKAGE_DIR}")


def models_dir() -> Path:
    """The folder holding `models/<robot>/` and `models/common/`."""
    return _data_dir("models")


def tasks_dir() -> Path:
    """The folder holding the dm_control task modules `tasks/<domain>.py`.

    In the wheel that is the package `softjump/tasks` itself; in a checkout `softjump/tasks`
    holds only its `__init__.py` and the modules sit in the top-level `tasks/`.
    """
    for candidate in (_PACKAGE_DIR / "tasks", _PACKAGE_DIR.parent / "tasks"):
        if any(p.name != "__init__.py" for p in candidate.glob("*.py")):
            return candidate
    raise FileNotFoundError(f"softjump task modules not found beside {_PACKAGE_DIR}")


def robot_dir(robot: str) -> Path:
    """`models/<robot>/`, which must exist."""
    path = models_dir() / robot
    if not path.is_dir():
        known = sorted(p.name for p in models_dir().iterdir() if p.is_dir())
        raise ValueError(f"unknown robot {robot!r}; known: {known}")
    return path


def model_file(robot: str, filename: str) -> Path:
    """A file of `models/<robot>/`, e.g. `model_file("jumper", "scene.xml")`."""
    path = robot_dir(robot) / filename
    if not path.exists():
        raise FileNotFoundError(f"{path} does not exist")
    return path


def calibration_file(robot: str, name: str) -> Path:
    """`models/<robot>/calibration/<name>.json` (may not exist yet)."""
    return robot_dir(robot) / "calibration" / f"{name}.json"
