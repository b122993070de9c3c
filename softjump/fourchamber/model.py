"""Every generated file of `models/fourchamber/`: the finger, the gripper and the crawler.

`scripts/generate_models.py` writes them and `tests/test_generated_models.py` compares them;
nothing in the package imports this module (each rig's builder is its own `*_model` module).
"""

from __future__ import annotations

from softjump.fourchamber import crawler_model, finger_model, gripper_model


def generated_files() -> dict[str, str]:
    """Path under `models/fourchamber/` -> file text, for every generated file of the robot."""
    return {
        **finger_model.generated_files(),
        **gripper_model.generated_files(),
        **crawler_model.generated_files(),
    }
