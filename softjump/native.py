"""Build and load softjump's C kernels (`softjump.bhsba.native`, `softjump.fourchamber.native`).

A kernel is one C file compiled on first use with the system C compiler against the MuJoCo
wheel's headers and library, without FMA contraction (the kernels do the Python reference's
operations in the same order on IEEE doubles, so the same numbers), into
`~/.cache/softjump` (`$XDG_CACHE_HOME/softjump`), named by a hash of the source, MuJoCo's
version and library. Without a compiler, or with `SOFTJUMP_NATIVE=0`, `build` returns None
and the robots run their Python paths.
"""

from __future__ import annotations

import ctypes
import hashlib
import os
import pathlib
import shutil
import subprocess
import tempfile

import mujoco
import numpy as np

_built: dict[pathlib.Path, ctypes.CDLL | None] = {}


def cache_dir() -> pathlib.Path:
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return pathlib.Path(base) / "softjump"


def enabled() -> bool:
    """False where `SOFTJUMP_NATIVE=0` asks for the Python paths."""
    return os.environ.get("SOFTJUMP_NATIVE", "1") != "0"


def build(source: pathlib.Path) -> ctypes.CDLL | None:
    """The compiled `source` (built once per process and cached on disk), or None where it
    cannot be built or loaded (no compiler, no MuJoCo headers, `SOFTJUMP_NATIVE=0`)."""
    if source in _built:
        return _built[source]
    _built[source] = None
    if not enabled():
        return None
    compiler = os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")
    root = pathlib.Path(mujoco.__file__).parent
    libs = sorted(root.glob("libmujoco.so*")) or sorted(root.glob("libmujoco*.dylib"))
    if compiler is None or not libs or not (root / "include" / "mujoco" / "mujoco.h").exists():
        return None
    key = hashlib.sha256(
        source.read_bytes() + mujoco.__version__.encode() + str(libs[0]).encode()
    ).hexdigest()[:16]
    out = cache_dir() / f"{source.stem}-{key}.so"
    if not out.exists():
        try:
            out.parent.mkdir(parents=True, exist_ok=True)
            with tempfile.TemporaryDirectory(dir=out.parent) as tmp:
                built = pathlib.Path(tmp) / out.name
                subprocess.run(
                    [compiler, "-O2", "-ffp-contract=off", "-fno-fast-math", "-shared", "-fPIC",
                     "-I", str(root / "include"), str(source), "-o", str(built),
                     str(libs[0]), f"-Wl,-rpath,{root}", "-lm"],
                    check=True, capture_output=True, timeout=120,
                )  # fmt: skip
                os.replace(built, out)  # atomic: a parallel build never loads half a file
        except (OSError, subprocess.SubprocessError):
            return None
    try:
        _built[source] = ctypes.CDLL(str(out))
    except OSError:
        return None
    return _built[source]


def ints(values) -> np.ndarray:
    """A C int array of `values` (a copy unless it is one already)."""
    return np.ascontiguousarray(values, dtype=np.intc)


def doubles(values) -> np.ndarray:
    """A C double array of `values` (a copy unless it is one already)."""
    return np.ascontiguousarray(values, dtype=np.float64)


__all__ = ["build", "cache_dir", "doubles", "enabled", "ints"]
