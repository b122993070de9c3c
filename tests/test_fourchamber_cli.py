"""`softjump fourchamber bend|pressures|payload` (seed 001)."""

import json
import math

import pytest
from numpy.testing import assert_allclose

from softjump.cli import main
from softjump.fourchamber import analytic, finger


def run(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_bend_worked_example(capsys):
    code, out, _ = run(capsys, "fourchamber", "bend", "--pressures", "100", "60", "0", "20", "--json")
    assert code == 0
    result = json.loads(out)
    curves = finger.FingerMechanics.load().curves
    ref = analytic.bend_from_pressures([100e3, 60e3, 0, 20e3], curves=curves)
    assert_allclose(result["model"]["angle_rad"], ref.angle_rad, rtol=1e-12)
    assert_allclose(result["simulation"]["angle_rad"], ref.angle_rad, rtol=2e-3)
    assert_allclose(result["simulation"]["direction_rad"], ref.direction_rad, atol=1e-3)
    assert {tuple(sorted(t["chambers"])) for t in result["terms"]} == {(1, 2), (1, 4), (1,)}
    # Hanging under its own weight the finger bends a little less.
    assert result["simulation_hanging"]["angle_rad"] < result["simulation"]["angle_rad"]


def test_pressures_round_trip(capsys):
    code, out, _ = run(
        capsys, "fourchamber", "pressures", "--direction", "60", "--angle", "40", "--json"
    )
    assert code == 0
    result = json.loads(out)
    assert_allclose(result["check"]["angle_rad"], math.radians(40), rtol=1e-9)
    assert_allclose(result["check"]["direction_rad"], math.radians(60), atol=1e-9)
    assert result["pressures_pa"][2] == result["pressures_pa"][3] == 0.0


@pytest.mark.parametrize(
    "argv, quoted",
    [
        (("fourchamber", "bend", "--pressures", "-5", "0", "0", "0"), "-5"),
        (("fourchamber", "bend", "--pressures", "nan", "0", "0", "0"), "nan"),
        (("fourchamber", "pressures", "--direction", "90", "--angle", "80"), "reaches 0 to"),
        (("fourchamber", "payload", "--object", "teapot"), "teapot"),
        (("fourchamber", "payload", "--object", "ball", "--pressure", "-1"), "-1"),
    ],
)
def test_bad_input_exits_2(capsys, argv, quoted):
    code, _, err = run(capsys, *argv)
    assert code == 2
    assert quoted in err


def test_payload_ball_at_100_kpa(capsys):
    """Found by simulation: the gripper holds at least the tennis ball's own 58 g."""
    code, out, _ = run(capsys, "fourchamber", "payload", "--object", "ball", "--json")
    assert code == 0
    result = json.loads(out)
    assert result["holds_own_mass"]
    assert result["payload_kg"] >= result["object_mass_kg"] - 0.002
    held = [t["mass_kg"] for t in result["trials"] if t["held"]]
    slipped = [t["mass_kg"] for t in result["trials"] if not t["held"]]
    assert max(held) == pytest.approx(result["payload_kg"])
    assert min(slipped) > result["payload_kg"]
