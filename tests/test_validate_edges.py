"""`softjump validate`'s and the calibration loader's refusals: a missing --fit file, another
robot's file, an output folder that is not there (refused before any simulation)."""

from __future__ import annotations

import shutil

from softjump import paths, validate
from softjump.cli import main


def test_a_missing_fit_file_is_refused_naming_it(tmp_path, capsys):
    missing = tmp_path / "missing.json"
    assert main(["validate", "fourchamber", "--fit", str(missing), "--json"]) == 2
    err = capsys.readouterr().err
    assert str(missing) in err and len(err.strip().splitlines()) == 1


def test_another_robots_fit_file_is_refused(tmp_path, capsys):
    other = tmp_path / "fit.json"
    shutil.copy(paths.calibration_file("fourchamber", "fit"), other)
    assert main(["validate", "jumper", "--fit", str(other), "--json"]) == 2
    err = capsys.readouterr().err
    assert "'fourchamber'" in err and "'jumper'" in err


def test_an_output_folder_that_is_not_there_is_refused_before_the_reports(
    tmp_path, capsys, monkeypatch
):
    def no_report(*args, **kwargs):
        raise AssertionError("simulated before checking the output folder")

    monkeypatch.setattr(validate, "report", no_report)
    out = tmp_path / "nowhere" / "validation.md"
    assert main(["validate", "bhsba", "--out", str(out), "--no-plots"]) == 2
    assert "nowhere" in capsys.readouterr().err
