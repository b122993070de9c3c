"""Committed model files equal what their generators write (one source of truth: the params)."""

from __future__ import annotations

import importlib.util
import sys

import pytest

from softjump import paths

_spec = importlib.util.spec_from_file_location(
    "generate_models", paths.models_dir().parent / "scripts" / "generate_models.py"
)
generate_models = importlib.util.module_from_spec(_spec)
sys.modules["generate_models"] = generate_models
_spec.loader.exec_module(generate_models)


def _cases():
    for robot in generate_models.ROBOTS:
        for relative in generate_models.generated(robot):
            yield robot, relative


@pytest.mark.parametrize("robot, relative", sorted(_cases()))
def test_committed_file_matches_generator(robot, relative):
    expected = generate_models.generated(robot)[relative]
    committed = (paths.models_dir() / robot / relative).read_text()
    assert committed == expected, (
        f"models/{robot}/{relative} is stale: run `python scripts/generate_models.py`"
    )


@pytest.mark.parametrize("robot", generate_models.ROBOTS)
def test_every_committed_model_file_has_a_generator(robot):
    root = paths.models_dir() / robot
    committed = {
        str(p.relative_to(root)) for p in root.rglob("*") if p.suffix in (".xml", ".obj", ".stl")
    }
    assert committed, f"models/{robot} has no model files"
    assert committed <= set(generate_models.generated(robot)), committed - set(
        generate_models.generated(robot)
    )
