"""The README's two set-up commands and CI agree (CI runs the README's test command)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


def _readme_commands() -> list[str]:
    text = (REPO / "README.md").read_text()
    block = re.search(r"```\n(.*?)```", text, re.DOTALL)
    assert block, "README must open with a code block of the two set-up commands"
    return [line for line in block.group(1).splitlines() if line.strip()]


def test_readme_opens_with_demo_and_test_commands():
    commands = _readme_commands()
    assert len(commands) == 2
    assert "softjump demo" in commands[0]
    assert "pytest" in commands[1]


def test_ci_runs_the_readme_test_command():
    ci = (REPO / ".ci" / "run").read_text()
    assert _readme_commands()[1] in ci.splitlines()


def test_the_readme_demo_lands_on_the_pillar_and_films_it(tmp_path, capsys):
    """The README's first command: `softjump demo` designs the preset pressure for the seed's
    130 mm pillar (80 mm away), verifies the robot comes to rest on its top, writes the mp4."""
    import imageio

    from softjump.cli import main

    out = tmp_path / "pillar.mp4"
    assert main(["demo", "--out", str(out), "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    design, video = report["design"], report["video"]
    assert design["verified"] is True
    assert design["rest_z_m"] > 0.13  # above the pillar's 130 mm top, not on the floor
    assert video["path"] == str(out) and out.stat().st_size > 0
    with imageio.get_reader(out, format="FFMPEG") as reader:
        assert reader.count_frames() == video["frames"] > 0
        assert reader.get_meta_data()["fps"] == pytest.approx(video["frame_rate_hz"])
    # Slow motion: the frames sample simulated time `slowdown` times faster than they play.
    assert video["sample_rate_hz"] == pytest.approx(video["slowdown"] * video["frame_rate_hz"])
    assert video["duration_s"] == pytest.approx(video["frames"] / video["frame_rate_hz"])
    assert [p.name for p in tmp_path.iterdir()] == ["pillar.mp4"]  # no temp file left
