"""Tamper-evident calibration files (format 2): a hand edit of a committed file is refused by
name, through the robots' loaders and through the command line (exit 2, one line naming the
file and the key). Every case edits a COPY of the file (`paths.calibration_file` patched)."""

from __future__ import annotations

import json
import re
import shutil
import subprocess

import pytest

from softjump import calibration, paths
from softjump.bhsba import params as bhsba_params
from softjump.bhsba import sba_actuator
from softjump.cli import main
from softjump.fourchamber import finger as fourchamber_finger
from softjump.jumper import SnapModel

# A command that loads each robot's file first (and stops there on an error).
CLI = {
    "jumper": ["jump", "--pressure", "40", "--json"],
    "fourchamber": ["fourchamber", "pressures", "--direction", "30", "--angle", "45", "--json"],
    "bhsba": ["bhsba", "swing", "--variant", "h-sba", "--json"],  # the spine loads sba.json
}
FILE = {"jumper": "shell", "fourchamber": "unit", "bhsba": "sba"}


def _load(robot):
    """The robot's own loader of its shipped file."""
    if robot == "jumper":
        return SnapModel.load()
    if robot == "fourchamber":
        return fourchamber_finger.FingerMechanics.load()
    # The spine variants load sba.json (the free SBA bends on sba_fem.json, README "Swing ordering").
    return bhsba_params.BhsbaParams(variant="h-sba").actuator


def _negate(column):
    return [-x for x in column]


def _one_point(curve):
    return {column: numbers[:1] for column, numbers in curve.items()}


# (robot, edit of the raw JSON, the key the refusal names)
TAMPERED = {
    "negated_torque_map": (
        "bhsba",
        lambda raw: raw["curves"]["torque_map"].update(
            torque_nm=_negate(raw["curves"]["torque_map"]["torque_nm"])
        ),
        "curves/torque_map",
    ),
    "negated_theta_1": (
        "jumper",
        lambda raw: raw["values"].update(theta_1_rad=-raw["values"]["theta_1_rad"]),
        "values/theta_1_rad",
    ),
    "deleted_curve": (
        "fourchamber",
        lambda raw: raw["curves"].pop("dual_chamber"),
        "curves/dual_chamber",
    ),
    "curve_cut_to_one_point": (
        "fourchamber",
        lambda raw: raw["curves"].update(single_chamber=_one_point(raw["curves"]["single_chamber"])),
        "curves/single_chamber",
    ),
    "ragged_column": (
        "fourchamber",
        lambda raw: raw["curves"]["single_chamber"]["unit_angle_rad"].pop(),
        "curve 'single_chamber' has ragged columns: 'unit_angle_rad' has 20 points",
    ),
    "deleted_value": (
        "jumper",
        lambda raw: raw["values"].pop("theta_2_rad"),
        "values/theta_2_rad",
    ),
}


@pytest.fixture
def copy_of(tmp_path, monkeypatch):
    """`copy_of(robot, name)`: the path of a copy that the package now loads for that file."""
    shipped = paths.calibration_file
    copies = {}

    def calibration_file(robot, name):
        return copies.get((robot, name)) or shipped(robot, name)

    def make(robot, name):
        copy = tmp_path / robot / f"{name}.json"
        copy.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(shipped(robot, name), copy)
        copies[(robot, name)] = copy
        return copy

    monkeypatch.setattr(paths, "calibration_file", calibration_file)
    sba_actuator.load_actuator.cache_clear()  # loads are cached by name
    sba_actuator.actuator_on_spine_of.cache_clear()
    yield make
    sba_actuator.load_actuator.cache_clear()
    sba_actuator.actuator_on_spine_of.cache_clear()


def _edit(path, change):
    raw = json.loads(path.read_text())
    change(raw)
    path.write_text(json.dumps(raw, indent=2))
    return raw


def _one_line_naming(stderr: str, *names: str) -> None:
    assert "Traceback" not in stderr
    assert len(stderr.strip().splitlines()) == 1, stderr
    for name in names:
        assert name in stderr, (name, stderr)


@pytest.mark.parametrize("case", sorted(TAMPERED))
def test_tampered_file_is_refused_by_the_loader(copy_of, case):
    robot, change, key = TAMPERED[case]
    copy = copy_of(robot, FILE[robot])
    _edit(copy, change)
    with pytest.raises(calibration.CalibrationError) as err:
        _load(robot)
    _one_line_naming(str(err.value), str(copy), key)


@pytest.mark.parametrize("case", sorted(TAMPERED))
def test_tampered_file_is_refused_by_the_cli(copy_of, capsys, case):
    robot, change, key = TAMPERED[case]
    copy = copy_of(robot, FILE[robot])
    _edit(copy, change)
    assert main(CLI[robot]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    _one_line_naming(captured.err, str(copy), key)


def test_the_first_changed_key_in_sorted_order_is_named(copy_of):
    copy = copy_of("jumper", "shell")
    _edit(copy, lambda raw: raw["values"].update(theta_2_rad=1.0, snap_energy_j=1.0))
    with pytest.raises(calibration.CalibrationError, match="values/snap_energy_j"):
        SnapModel.load()


def test_an_edited_notes_or_hash_is_refused(copy_of):
    copy = copy_of("jumper", "shell_seed")
    raw = _edit(copy, lambda raw: raw.update(notes=raw["notes"] + " edited"))
    with pytest.raises(calibration.CalibrationError, match="notes does not match"):
        SnapModel.load(name="shell_seed")
    raw["notes"] = raw["notes"].removesuffix(" edited")
    raw["content_sha256"] = "0" * 64
    copy.write_text(json.dumps(raw))
    with pytest.raises(calibration.CalibrationError, match="content_sha256 does not match"):
        SnapModel.load(name="shell_seed")


# The same damage written with fresh hashes (as a generator with a bug would write it): the
# loaders' own checks name the file, the curve and the column before anything uses them.
RESEALED = {
    "deleted_curve": ("fourchamber", "required curve 'dual_chamber' missing"),
    "curve_cut_to_one_point": (
        "fourchamber",
        "curve 'single_chamber' column 'pressure_pa' has 1 points, needs at least 2",
    ),
    "deleted_value": ("jumper", "required values missing: ['theta_2_rad']"),
}


@pytest.mark.parametrize("case", sorted(RESEALED))
def test_a_resealed_damaged_file_is_refused_before_use(copy_of, reseal_calibration, case):
    robot, message = RESEALED[case]
    copy = copy_of(robot, FILE[robot])
    reseal_calibration(_edit(copy, TAMPERED[case][1]), copy)
    with pytest.raises(calibration.CalibrationError, match=re.escape(message)) as err:
        _load(robot)
    assert str(copy) in str(err.value)


@pytest.mark.parametrize("curve", ["blocked_torque", "torque_map"])
def test_bhsba_curves_are_checked_before_use(copy_of, reseal_calibration, curve):
    copy = copy_of("bhsba", "sba")
    raw = _edit(copy, lambda raw: raw["curves"].update({curve: _one_point(raw["curves"][curve])}))
    reseal_calibration(raw, copy)
    with pytest.raises(calibration.CalibrationError, match=f"curve '{curve}' column") as err:
        _load("bhsba")
    assert str(copy) in str(err.value)


def test_a_version_1_file_is_refused_with_how_to_regenerate(copy_of):
    copy = copy_of("jumper", "shell_seed")
    _edit(copy, lambda raw: raw.update(format_version=1))
    with pytest.raises(calibration.CalibrationError, match="format_version 1.*regenerate"):
        SnapModel.load(name="shell_seed")


def _git_show(revision_path: str) -> str | None:
    root = paths.models_dir().parent
    try:
        done = subprocess.run(
            ["git", "-C", str(root), "show", revision_path],
            capture_output=True, text=True, check=False, timeout=30,
        )  # fmt: skip
    except (OSError, subprocess.TimeoutExpired):
        return None
    return done.stdout if done.returncode == 0 else None


# The last commit whose files were format 1 (the conversion, scripts/calibration_v2.py, follows).
_VERSION_1_COMMIT = "9a11fe4"


@pytest.mark.parametrize(
    "robot, name",
    [(r, n) for r, names in {"jumper": ("shell", "shell_seed"), "fourchamber": ("unit", "unit_fem"),
                             "bhsba": ("sba", "sba_fem")}.items() for n in names],
)  # fmt: skip
def test_converted_files_hold_the_version_1_numbers(robot, name):
    """The format-2 files carry the version-1 files' inputs, values and curves bit for bit."""
    old_text = _git_show(f"{_VERSION_1_COMMIT}:models/{robot}/calibration/{name}.json")
    if old_text is None:
        pytest.skip("not a git checkout with the version-1 commit")
    old = json.loads(old_text)
    assert old["format_version"] == 1
    new = calibration.load(robot, name)
    assert new.inputs_sha256 == old["inputs_sha256"]
    assert new.inputs == old["inputs"]
    assert json.dumps(new.values, sort_keys=True) == json.dumps(
        {k: float(v) for k, v in old["values"].items()}, sort_keys=True
    )
    assert json.dumps(new.curves, sort_keys=True) == json.dumps(
        {k: {c: [float(x) for x in v] for c, v in cols.items()} for k, cols in old["curves"].items()},
        sort_keys=True,
    )
