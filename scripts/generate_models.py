"""Write every generated model file under models/ from its robot's `generated_files()`."""

from __future__ import annotations

import importlib
import sys

from softjump import jsonio, paths

ROBOTS = ("jumper", "fourchamber", "bhsba")


def generated(robot: str) -> dict[str, str]:
    try:
        module = importlib.import_module(f"softjump.{robot}.model")
    except ModuleNotFoundError:
        return {}
    if not hasattr(module, "generated_files"):
        return {}
    files = dict(module.generated_files())
    for name in dir(module):
        if name.endswith("_generated_files") and callable(getattr(module, name)):
            files.update(getattr(module, name)())
    return files


def main() -> int:
    for robot in ROBOTS:
        for relative, text in generated(robot).items():
            path = paths.models_dir() / robot / relative
            jsonio.write_text_atomic(path, text)
            print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
