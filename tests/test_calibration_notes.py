"""Docs that travel: a calibration file's notes are a fixed pointer to its model README's
"Calibration: <file>" section (a prose edit is not a data edit), and the README says which paper
each seed file is (the seeds are not in the sdist)."""

from __future__ import annotations

import importlib
import re

import pytest

from softjump import calibration, paths

FILES = [
    ("jumper", "shell"),
    ("jumper", "shell_seed"),
    ("fourchamber", "unit"),
    ("fourchamber", "unit_fem"),
    ("bhsba", "sba"),
    ("bhsba", "sba_fem"),
    ("jumper", "shell_fem3d"),
    ("fourchamber", "unit_fem3d"),
    ("fourchamber", "unit_stress_fem3d"),
    ("bhsba", "sba_fem3d"),
]


@pytest.mark.parametrize("robot, name", FILES)
def test_notes_point_to_the_model_readme(robot, name):
    cal = calibration.load(robot, name)
    generator = importlib.import_module(cal.generator)
    # sba_fem adds the FEM run's own report of where it stopped ("Ends: ...").
    assert cal.notes.partition("\nEnds: ")[0] == generator.NOTES
    assert generator.NOTES == f"See models/{robot}/README.md, 'Calibration: {name}.json'"
    readme = (paths.robot_dir(robot) / "README.md").read_text()
    assert f"\n## Calibration: {name}.json\n" in readme
    # The generator's docstring is one short paragraph, not the derivation (now in the README).
    doc = generator.__doc__.strip()
    assert "\n\n" not in doc and len(doc) < 700
    assert f"Calibration: {name}.json" in " ".join(doc.split())


def test_readme_names_each_seeds_paper():
    readme = (paths.models_dir().parent / "README.md").read_text()
    section = readme.split("## Seed papers", 1)[1].split("\n## ", 1)[0]
    rows = [line for line in section.splitlines() if re.match(r"\| 00[012] \|", line)]
    assert [row.split("|")[2].strip() for row in rows] == [
        "`000_1f52223c87bac0ff.txt`",
        "`001_32330e2d4f7554c5.txt`",
        "`002_ff9d69c7e7fbcbc5.txt`",
    ]
    assert "doi:10.1016/j.eml.2024.102242" in rows[0]
    assert "Leveraging elastic instabilities for amplified performance" in rows[2]
    for robot in ("jumper", "fourchamber", "bhsba"):
        assert "Seed papers" in " ".join((paths.robot_dir(robot) / "README.md").read_text().split())
