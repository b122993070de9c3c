"""Continuous jumping (softjump.jumper.hop), the terrains, and the into-the-bottle design."""

from __future__ import annotations

import json
import math

import mujoco
import numpy as np
import pytest

from softjump.cli import main
from softjump.jumper import SnapModel, episodes, hop, simulate_jump, terrain
from softjump.jumper import snap as snap_lib
from softjump.jumper.bottle import Bottle
from softjump.jumper.design import design_bottle_into
from softjump.jumper.params import DEFAULT_PARAMS

_P = hop.DEFAULT_PRESSURE_PA


@pytest.fixture(scope="module")
def flat_run() -> hop.HopResult:
    return hop.hop(_P, 5, "flat", 0)


def test_refill_time_is_the_line_lag_to_p_c():
    # First-order line from 0 to p_c under preset p_i: -tau ln(1 - p_c/p_i), tau = 5 ms
    # (JumperParams.pulse_time_constant_s); at 40 kPa and p_c = 28.25 kPa: 6.12 ms.
    snap = SnapModel.load()
    expected = -5.0e-3 * math.log(1.0 - snap.snap_pressure_pa / 40.0e3)
    assert hop.refill_time_s(40.0e3, snap) == pytest.approx(expected, rel=1e-12)
    assert expected == pytest.approx(6.12e-3, abs=0.01e-3)


@pytest.fixture(scope="module")
def stones_run() -> hop.HopResult:
    return hop.hop(_P, 5, "stones", 0)  # the done-when's `softjump jumper hop --terrain stones`


@pytest.mark.parametrize("run_name", ["flat_run", "stones_run"])
def test_each_of_five_jumps_is_a_snap_of_the_same_cycle(request, run_name):
    run = request.getfixturevalue(run_name)
    snap = SnapModel.load()
    assert len(run.jumps) == 5
    # Eq. 4: every snap's budget is the preset's, U_t = U_s + 0.12 p_i V_1.
    u_t = snap.snap_energy_j + 0.12 * _P * snap.snap_volume_change_m3
    # The chamber is compared with p_c every CHECK_S; over one check the first-order line
    # (tau = 5 ms) rises at most (p_i - p_c)(1 - exp(-CHECK_S / tau)) past it.
    tau = DEFAULT_PARAMS.pulse_time_constant_s
    overshoot = (_P - snap.snap_pressure_pa) * (1.0 - math.exp(-snap_lib.CHECK_S / tau))
    for jump in run.jumps:
        assert jump.supply_pressure_pa == _P
        assert jump.total_energy_j == pytest.approx(u_t, rel=1e-12)
        # The shell had returned: the bar was back at theta_1 (within RETURN_TOL_RAD) ...
        assert abs(jump.snap_bar_angle_rad - snap.theta_1_rad) < hop.RETURN_TOL_RAD
        # ... and the snap fired when the refilled chamber reached p_c, not before or late.
        low = snap.snap_pressure_pa * (1.0 - snap_lib.SNAP_RTOL)
        assert low <= jump.snap_chamber_pa <= snap.snap_pressure_pa + overshoot
        # Each fill starts vented (below VENTED_FRACTION p_c) and takes the closed-form refill
        # -tau ln(1 - p_c/p_i) to p_c: the next snap of the same cycle (2 checks of slack).
        assert jump.snap_time_s - jump.command_time_s == pytest.approx(
            run.refill_time_s, abs=2 * snap_lib.CHECK_S
        )
    # Between snaps: the vent, the shell's return (SHELL_RETURN_S) and a refill at least.
    intervals = run.snap_intervals_s()
    assert intervals.shape == (4,)
    assert np.all(intervals >= hop.SHELL_RETURN_S + run.refill_time_s)


def test_first_jump_on_flat_is_the_single_jump(flat_run):
    # The cycle's first snap is simulate_jump's jump: the same landing within 1 mm.
    single = simulate_jump(_P)
    first = flat_run.jumps[0]
    assert first.jumped
    assert first.landing_m[0] == pytest.approx(single.landing_point_m[0], abs=1e-3)
    assert first.apex_z_m == pytest.approx(single.apex_height_m, abs=1e-3)


def test_flat_progress_and_the_upside_down_landing_is_reported_stuck(flat_run):
    # Forward progress: at least 90 % of the single jump's landing range (the robot settles a
    # few mm back from its touch-down point).
    assert flat_run.distance_m >= 0.9 * simulate_jump(_P).landing_range_m
    # At 40 kPa the fitted jumper spins ~200 deg in flight and rests on its cap (tilt pi within
    # 5 deg); beyond STUCK_TILT_RAD (60 deg, ASSUMPTION) for the rest of the run: stuck.
    assert flat_run.jumps[0].rest_tilt_rad == pytest.approx(math.pi, abs=math.radians(5))
    assert flat_run.stuck_from == 0
    assert not any(j.jumped for j in flat_run.jumps[1:])  # a snap on its back lifts < 5 mm


def test_stones_progress(stones_run):
    run = stones_run
    # Stones of 4-12 mm (ASSUMPTION) do not stop it: the first jump still makes >= 80 % of
    # the flat jump's range.
    assert run.distance_m >= 0.8 * simulate_jump(_P).landing_range_m


def test_terrains_are_seeded_and_named():
    assert terrain.scene_xml("stones", 1) == terrain.scene_xml("stones", 1)
    assert terrain.scene_xml("stones", 1) != terrain.scene_xml("stones", 2)
    for name in terrain.NAMES:
        model = hop.terrain_model(name, 0)
        for i in range(model.ngeom):
            assert mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, i), (name, i)
        assert model.ncam >= 2
    # The stone count follows the stated cover fraction: N = f A / E[pi a b], semi-axes a, b
    # independent and uniform; the few cleared from the start's 25 mm disc (~1 %) aside.
    s = terrain.STONES
    mean_a = 0.5 * sum(s.radius_range_m)
    drawn = terrain.scene_xml("stones", 0).count('name="stone_')
    expected = s.cover_fraction * 1.6 * 0.2 / (math.pi * mean_a**2)
    assert drawn == pytest.approx(expected, rel=0.05)


def test_cobblestones_are_slipperier_than_the_robot():
    # priority="1": the domes' friction (0.3, ASSUMPTION) is the pair's, not max(0.3, 0.8).
    model = hop.terrain_model("cobblestones", 0)
    gid = next(i for i in range(model.ngeom) if model.geom(i).name.startswith("cobble_"))
    assert model.geom_priority[gid] > model.geom_priority[model.geom("frame_collision").id]
    assert model.geom_friction[gid][0] == pytest.approx(terrain.COBBLESTONES.friction)
    assert DEFAULT_PARAMS.friction > terrain.COBBLESTONES.friction


def test_the_into_design_comes_to_rest_inside_the_bottle():
    design = design_bottle_into()
    bottle = Bottle()
    assert design.verified
    # Starts outside the bottle's footprint (body radius 60 mm + 3 mm wall + r_out 11.6 mm).
    assert design.start_x_m < -(bottle.body_radius_m + bottle.wall_thickness_m + 0.0116)
    rest = design.jump.rest_point_m
    assert np.hypot(rest[0], rest[1]) < bottle.body_radius_m
    assert rest[2] < bottle.shoulder_bottom_m
    # The descent clears the rim: the apex is above the 130 mm depth (seed 000 §3.4).
    assert design.jump.apex_height_m > bottle.depth_m
    # The bottle_enter task draws its start within 1 mm of the design's.
    low, high = episodes.ENTER_START_RANGE
    assert 0.5 * (low + high) == pytest.approx(design.start_x_m, abs=1e-4)
    assert high - low == pytest.approx(2e-3)


def test_design_bottle_into_cli(capsys):
    assert main(["design", "bottle", "--into", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["target"] == "bottle_into" and out["verified"] is True
    assert out["pressure_pa"] == pytest.approx(design_bottle_into().pressure_pa)


@pytest.mark.parametrize(
    "argv, named",
    [
        (["--terrain", "mud"], "'mud'"),
        (["--jumps", "0"], "got 0"),
        (["--jumps", "21"], "got 21"),
        (["--jumps", "two"], "'two'"),
        (["--pressure", "20"], "got 20"),
        (["--pressure", "201"], "got 201"),
        (["--pressure", "nan"], "nan"),
        (["--seed", "-1"], "got -1"),
        (["--seed", str(2**32)], f"got {2**32}"),
    ],
)
def test_bad_hop_input_exits_2_naming_the_value(capsys, argv, named):
    assert main(["jumper", "hop", *argv]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err
    assert named in err


def test_hop_api_rejects_bad_values():
    with pytest.raises(ValueError, match="jumps must be in"):
        hop.hop(_P, hop.MAX_JUMPS + 1)
    with pytest.raises(ValueError, match="seed must be"):
        hop.hop(_P, 1, "flat", 2**32)


def test_the_hop_task_action_is_the_next_jumps_preset():
    # [-1, 1] -> 0-200 kPa (softjump.actions): 0.5 commands 150 kPa (linear map), and the
    # cycle's first snap carries exactly that preset in its latch budget.
    from softjump import suite

    env = suite.load("jumper", "hop", task_kwargs={"random": 3})
    env.reset()
    for _ in range(20):  # 40 ms: the refill to p_c at 150 kPa takes 1.0 ms (closed form)
        env.step([0.5])
    budget = env.physics.cycle.latch.budget
    assert budget.pressure_pa == pytest.approx(150.0e3, rel=1e-12)
    assert hop.refill_time_s(150.0e3, SnapModel.load()) < 2e-3


def test_bench_hop_help_runs_nothing():
    import subprocess
    import sys
    from pathlib import Path

    script = Path(__file__).resolve().parents[1] / "scripts" / "bench_hop.py"
    out = subprocess.run(
        [sys.executable, str(script), "--help"],
        check=False,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert out.returncode == 0 and "--terrains" in out.stdout


def test_the_shell_return_does_not_kick_the_robot():
    # The latch target ramps to theta_1 over SHELL_RETURN_S (20 ms, ASSUMPTION): on soft sand
    # C at the next snap stays within MIN_RISE_M (5 mm) of where the robot came to rest (a step
    # to theta_1 threw it 43 mm up and 130 deg over before this snap).
    run = hop.hop(_P, 2, "sand", 0)
    rest, start = run.jumps[0].rest_m, run.jumps[1].start_m
    assert abs(start[2] - rest[2]) < hop.MIN_RISE_M
    assert np.hypot(*(start[:2] - rest[:2])) < hop.MIN_RISE_M


def test_hop_video_films_the_run_it_reports(tmp_path, capsys):
    # `softjump jumper hop --video`: frames every 1/fps s of simulated time from the first
    # chunk to the end of the run, decodable, and the robot in the last frame where the run
    # says it ended (at rest: within 1 mm).
    import imageio

    out = tmp_path / "hop.mp4"
    argv = ["jumper", "hop", "--jumps", "1", "--video", str(out), "--width", "64"]
    assert main([*argv, "--height", "48", "--fps", "20", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    video = result["video"]
    end_s = hop.hop(_P, 1).end_time_s  # the same run without the camera
    expected = math.floor((end_s - snap_lib.CHECK_S) * 20.0) + 1
    assert abs(video["frames"] - expected) <= 1
    with imageio.get_reader(out, format="FFMPEG") as reader:
        assert reader.count_frames() == video["frames"]
    last = np.array(video["robot_trajectory_m"][-1])
    assert last[0] == pytest.approx(result["distance_made_good_m"], abs=1e-3)


def test_hop_video_bad_input_exits_2_before_simulating(tmp_path, capsys):
    out = tmp_path / "hop.avi"
    assert main(["jumper", "hop", "--jumps", "1", "--video", str(out)]) == 2
    assert "'" + str(out) + "'" in capsys.readouterr().err
    assert not out.exists()
