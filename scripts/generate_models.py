"""Write every generated model file under models/ from its robot's `generated_files()`."""

from __future__ import annotations

import argparse
import importlib
import sys

from softjump import jsonio, paths

ROBOTS = ("jumper", "fourchamber", "bhsba")


def generated(robot: str) -> dict[str, str]:
    """Path under models/<robot>/ -> text, from `softjump.<robot>.model` (and its hooks)."""
    module = importlib.import_module(f"softjump.{robot}.model")
    files = dict(module.generated_files())
    for name in dir(module):
        if name.endswith("_generated_files") and callable(getattr(module, name)):
            files.update(getattr(module, name)())
    return files


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("robots", nargs="*", metavar="ROBOT", help=f"of {ROBOTS}; default: all")
    robots = parser.parse_args(argv).robots or ROBOTS
    unknown = [r for r in robots if r not in ROBOTS]
    if unknown:
        parser.error(f"unknown robot {unknown[0]!r}; known: {ROBOTS}")
    for robot in robots:
        for relative, text in generated(robot).items():
            path = paths.models_dir() / robot / relative
            jsonio.write_text_atomic(path, text, make_parents=True)
            print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
