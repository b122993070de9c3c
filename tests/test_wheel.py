"""The installed wheel works outside the repository: models/ and tasks/ ship inside it."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]

_CHECK = """
import json, softjump, softjump.paths as p
from softjump import suite
assert softjump.__file__.startswith({target!r}), softjump.__file__
assert str(p.models_dir()).startswith({target!r}), p.models_dir()
for domain, task in suite.ALL_TASKS:
    suite.load(domain, task, task_kwargs={{"random": 0}}).reset()
print(json.dumps({{"tasks": [list(t) for t in suite.ALL_TASKS]}}))
"""


@pytest.mark.slow
def test_wheel_installs_and_loads_every_task_outside_the_repo(tmp_path):
    dist = tmp_path / "dist"
    subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "wheel",
            "--no-deps",
            "--no-build-isolation",
            "-q",
            "-w",
            str(dist),
            str(REPO),
        ],
        check=True,
    )
    wheel = next(dist.glob("softjump-*.whl"))
    target = tmp_path / "site"
    subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "install",
            "--no-deps",
            "-q",
            "--target",
            str(target),
            str(wheel),
        ],
        check=True,
    )
    assert (target / "softjump" / "models" / "jumper" / "jumper.xml").is_file()
    assert (target / "softjump" / "tasks" / "jumper.py").is_file()
    workdir = tmp_path / "elsewhere"
    workdir.mkdir()
    env = dict(os.environ, PYTHONPATH=str(target), MUJOCO_GL="egl")
    out = subprocess.run(
        [sys.executable, "-c", _CHECK.format(target=str(target))],
        cwd=workdir,
        env=env,
        check=True,
        capture_output=True,
        text=True,
    )
    assert '"jumper", "pillar"' in out.stdout
