"""The fit engine, its file, `softjump fit|validate` and the validation page, on a closed form
(softjump.fit.synthetic: a projectile's range and apex at several launch heights)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from softjump import robots, validate, validate_page
from softjump.calibration import CalibrationError
from softjump.cli import main
from softjump.fit import engine, fitfile, synthetic
from softjump.fit.problem import Unknown
from softjump.records import RecordError, parse_record, records_document

TRUE = {"launch_speed_m_per_s": 7.0, "launch_angle_rad": 0.8}


@pytest.fixture
def registered(monkeypatch):
    """The projectile registered as a robot (only inside these tests)."""
    monkeypatch.setitem(robots.FIT_PROBLEMS, synthetic.ROBOT, synthetic.ProjectileProblem)


def _data_file(tmp_path, records, name="projectile.json"):
    path = tmp_path / name
    path.write_text(json.dumps(records_document(synthetic.ROBOT, records)))
    return path


def _unsupported():
    return parse_record(
        {
            "id": "projectile/energy",
            "quantity": "energy_ratio",
            "value": 0.5,
            "tolerance": {"relative": 0.1, "by": "ours"},
            "conditions": {},
            "source": {"user": "test"},
            "role": "check",
        },
        robot=synthetic.ROBOT,
    )


def test_fit_recovers_exact_parameters():
    result = engine.fit(
        synthetic.ProjectileProblem(), synthetic.synthetic_records(), progress=False
    )
    for name, value in TRUE.items():
        assert result.values[name] == pytest.approx(value, rel=1e-6)
    assert result.warnings == [] and all(r["pass"] for r in result.residuals)
    assert len(result.residuals) == 8  # the calibration records; check ones are not fitted
    assert result.n_simulations > 0 and result.wall_time_s > 0


def test_fit_with_noise_is_within_its_uncertainty():
    records = synthetic.synthetic_records(
        noise=0.01, rng=np.random.default_rng(3), heights_m=(0.0, 0.3, 0.6, 1.0, 1.5, 2.0)
    )
    result = engine.fit(synthetic.ProjectileProblem(), records, progress=False)
    for name, value in TRUE.items():
        sigma = result.uncertainties[name]
        assert sigma is not None and 0 < sigma < 0.05 * value
        assert abs(result.values[name] - value) < 3 * sigma
        assert result.uncertainty_kind[name] == "jacobian"


def test_fit_is_reproducible_bit_for_bit():
    records = synthetic.synthetic_records(noise=0.02, rng=np.random.default_rng(0))
    a = engine.fit(synthetic.ProjectileProblem(), records, progress=False)
    b = engine.fit(synthetic.ProjectileProblem(), records, progress=False)
    assert a.values == b.values and a.uncertainties == b.uncertainties and a.cost == b.cost
    assert a.n_simulations == b.n_simulations


def test_the_fit_on_threads_is_the_serial_fit_bit_for_bit(monkeypatch):
    """The global points and the Jacobians' points run side by side (softjump.parallel): the
    values, sigmas, cost and simulation count of one thread, bit for bit."""
    records = synthetic.synthetic_records(noise=0.02, rng=np.random.default_rng(0))
    monkeypatch.setenv("SOFTJUMP_THREADS", "1")
    serial = engine.fit(synthetic.ProjectileProblem(), records, progress=False)
    monkeypatch.setenv("SOFTJUMP_THREADS", "3")
    threaded = engine.fit(synthetic.ProjectileProblem(), records, progress=False)
    assert (threaded.values, threaded.uncertainties) == (serial.values, serial.uncertainties)
    assert (threaded.cost, threaded.n_simulations) == (serial.cost, serial.n_simulations)


def test_a_point_two_threads_ask_for_is_simulated_once(monkeypatch):
    """The default point at the middle of the box is also a Latin-hypercube point (one unknown,
    4 k + 4 points): on threads it is simulated once, as serially, so the simulation count (in
    the fit file's notes) is the serial one."""
    import time

    from softjump.fit.problem import Unknown

    class Slow(synthetic.ProjectileProblem):
        def __init__(self):
            super().__init__()
            angle = Unknown("launch_angle_rad", 0.0, 1.0, 0.5, "linear", "x", "y")
            self.unknowns = (self.unknowns[0], angle)

        def predict(self, values, records):
            time.sleep(0.02)  # both threads inside predict at once
            return super().predict(values, records)

    records = synthetic.synthetic_records(noise=0.02, rng=np.random.default_rng(0))
    counts = {}
    for threads in ("1", "4"):
        monkeypatch.setenv("SOFTJUMP_THREADS", threads)
        result = engine.fit(Slow(), records, names=["launch_angle_rad"], progress=False)
        counts[threads] = (result.values["launch_angle_rad"], result.n_simulations)
    assert counts["4"] == counts["1"]


def test_once_cache_computes_each_key_once_for_concurrent_askers():
    import threading

    from softjump import parallel

    cache, calls, start = parallel.OnceCache(), [], threading.Barrier(4)

    def ask(_):
        start.wait()
        return cache.get("k", lambda: calls.append(1) or len(calls))

    assert parallel.map_ordered(ask, range(4), workers=4) == [1, 1, 1, 1]
    assert calls == [1]


def test_a_parameter_on_its_bound_warns():
    problem = synthetic.ProjectileProblem(speed_high_m_per_s=5.0)  # the data want 7 m/s
    result = engine.fit(problem, synthetic.synthetic_records(), progress=False)
    assert result.values["launch_speed_m_per_s"] == pytest.approx(5.0)
    assert any("launch_speed_m_per_s is on its upper bound" in w for w in result.warnings)
    assert result.uncertainty_kind["launch_speed_m_per_s"] == "one-sided"


def test_a_parameter_no_record_depends_on_warns():
    problem = synthetic.ProjectileProblem(extra=True)
    result = engine.fit(problem, synthetic.synthetic_records(), progress=False)
    assert result.uncertainties["spin_rad_per_s"] is None
    assert any("spin_rad_per_s is not identifiable" in w for w in result.warnings)
    assert result.informed_by["spin_rad_per_s"] == []
    assert "projectile/apex_height_m_0mm" in result.informed_by["launch_angle_rad"]
    assert result.values["launch_angle_rad"] == pytest.approx(0.8, rel=1e-6)


def test_only_the_named_parameters_are_fitted():
    problem = synthetic.ProjectileProblem()
    records = synthetic.synthetic_records(angle_rad=0.6)  # the default angle
    result = engine.fit(problem, records, names=["launch_speed_m_per_s"], progress=False)
    assert result.fitted == ("launch_speed_m_per_s",) and result.values["launch_angle_rad"] == 0.6
    assert result.values["launch_speed_m_per_s"] == pytest.approx(7.0, rel=1e-6)


def test_write_and_check_round_trip(tmp_path, reseal_calibration):
    problem, records = (
        synthetic.ProjectileProblem(),
        synthetic.synthetic_records(noise=0.01, rng=np.random.default_rng(1)),
    )
    path = tmp_path / "fit.json"
    result = engine.fit(problem, records, progress=False)
    cal = fitfile.write_fit(result, problem, records, path=path)
    assert (
        cal.source == "fit" and cal.values["launch_angle_rad"] == result.values["launch_angle_rad"]
    )
    assert cal.values["launch_angle_rad_sigma"] == result.uncertainties["launch_angle_rad"]
    assert cal.inputs["records_sha256"] == result.records_sha256
    assert fitfile.check_fit(problem, records, path=path)["ok"] is True
    changed = [
        *records[:-3],
        parse_record({**records[-3].to_dict(), "value": 1.0}, robot=synthetic.ROBOT),
        *records[-2:],
    ]
    with pytest.raises(
        CalibrationError,
        match=r"stale, its inputs differ in \['record_ids', "
        r"'records_sha256'\]|stale, its inputs differ in \['records_sha256'\]",
    ):
        fitfile.check_fit(problem, changed, path=path)
    raw = json.loads(path.read_text())
    raw["values"]["launch_angle_rad"] = 0.7
    path.write_text(json.dumps(raw))  # a hand edit: refused by the file's content hash
    with pytest.raises(CalibrationError, match="values/launch_angle_rad does not match"):
        fitfile.check_fit(problem, records, path=path)
    resealed = reseal_calibration(raw, path)  # hashes made to fit: the refit still disagrees
    with pytest.raises(CalibrationError, match="launch_angle_rad: shipped 0.7"):
        fitfile.check_fit(problem, records, path=resealed)


class _Interrupted(synthetic.ProjectileProblem):
    def predict(self, values, records):
        if self.predict_calls >= 5:
            raise KeyboardInterrupt
        return super().predict(values, records)


def test_an_interrupted_fit_leaves_the_previous_file(tmp_path, registered, monkeypatch):
    data = _data_file(tmp_path, synthetic.synthetic_records())
    out = tmp_path / "fit.json"
    assert main(["fit", "projectile", "--data", str(data), "--out", str(out), "--quiet"]) == 0
    before = out.read_bytes()
    monkeypatch.setitem(robots.FIT_PROBLEMS, synthetic.ROBOT, _Interrupted)
    # Ctrl-C: the CLI exits 130 with one line (softjump.interrupts), the old file untouched.
    assert main(["fit", "projectile", "--data", str(data), "--out", str(out), "--quiet"]) == 130
    assert out.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fit.json", "projectile.json"]


def test_cli_fit_json_and_check(tmp_path, registered, capsys):
    data = _data_file(tmp_path, synthetic.synthetic_records())
    out = tmp_path / "fit.json"
    argv = ["fit", "projectile", "--data", str(data), "--out", str(out), "--quiet"]
    assert main([*argv, "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["values"]["launch_speed_m_per_s"] == pytest.approx(7.0, rel=1e-6)
    assert report["path"] == str(out) and len(report["residuals"]) == 8
    assert main([*argv, "--check", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["ok"] is True
    assert main(argv) == 0
    assert "launch_speed" in capsys.readouterr().out


@pytest.mark.parametrize(
    "argv, message",
    [
        (["fit", "nosuchrobot"], "unknown robot 'nosuchrobot'"),
        (["fit", "projectile", "--params", "mass_kg"], "unknown parameter 'mass_kg'"),
        (["validate", "nosuchrobot"], "unknown robot 'nosuchrobot'"),
    ],
)
def test_cli_bad_names_exit_2(registered, capsys, argv, message):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1


def test_cli_fit_of_a_robot_without_a_problem_exits_2(monkeypatch, capsys):
    """A robot that declares no fit problem (every robot has one today: one is removed here)."""
    monkeypatch.delitem(robots.FIT_PROBLEMS, "bhsba")
    assert main(["fit", "bhsba"]) == 2
    err = capsys.readouterr().err
    assert "no fit problem for robot 'bhsba'" in err and len(err.strip().splitlines()) == 1


def test_cli_bad_data_exits_2_naming_file_id_and_field(tmp_path, registered, capsys):
    raw = records_document(synthetic.ROBOT, synthetic.synthetic_records()[:2])
    raw["records"][1]["tolerance"] = {"relative": -0.1, "by": "ours"}
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(raw))
    for command in ("fit", "validate"):
        assert main([command, "projectile", "--data", str(path)]) == 2
        err = capsys.readouterr().err.strip()
        assert str(path) in err and raw["records"][1]["id"] in err
        assert "'tolerance.relative'" in err and len(err.splitlines()) == 1


def test_validate_lists_every_record_and_renders_the_page(tmp_path, registered, capsys):
    problem, records = synthetic.ProjectileProblem(), synthetic.synthetic_records()
    records.append(_unsupported())
    fit_path = tmp_path / "fit.json"
    fitfile.write_fit(engine.fit(problem, records, progress=False), problem, records, fit_path)
    rows = validate.validate("projectile", records, fit_path=fit_path)
    assert [r["id"] for r in rows] == [r.id for r in records]
    by_id = {r["id"]: r for r in rows}
    assert by_id["projectile/energy"]["model_value"] is None
    assert by_id["projectile/energy"]["pass"] is None and by_id["projectile/energy"]["reason"]
    assert all(r["pass"] for r in rows if r["id"] != "projectile/energy")  # checks predicted
    summary = validate.summary(rows)
    assert summary["check_total_count"] == 3 and summary["check_passed_count"] == 2
    page = validate_page.render_page(
        ["projectile"], {"projectile": records}, {"projectile": fit_path}
    )
    for record in records:
        assert f"`{record.id}`" in page
    assert "Calibration 8/8 passed, check 2/3 passed" in page and "### Findings" in page
    assert "(validation/projectile_range_m.png)" in page
    assert page == validate_page.render_page(
        ["projectile"], {"projectile": records}, {"projectile": fit_path}
    )
    pytest.importorskip("matplotlib")
    out = validate_page.write_page(
        ["projectile"],
        tmp_path / "validation.md",
        {"projectile": records},
        {"projectile": fit_path},
    )
    assert out.read_text() == page
    assert (tmp_path / "validation" / "projectile_apex_height_m.png").stat().st_size > 0


def test_cli_validate_json(tmp_path, registered, capsys):
    data = _data_file(tmp_path, [*synthetic.synthetic_records(), _unsupported()])
    assert main(["validate", "projectile", "--data", str(data), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert len(out["records"]) == 11 and out["summary"]["projectile"]["not_computed_count"] == 1
    assert {
        "id",
        "role",
        "seed_value",
        "model_value",
        "relative_error",
        "tolerance",
        "pass",
        "unit",
    } <= set(out["records"][0])
    assert main(["validate", "projectile", "--data", str(data)]) == 0
    assert "projectile: calibration" in capsys.readouterr().out


class _Tied(synthetic.ProjectileProblem):
    """A third unknown that only ever multiplies the speed: the pair is not separable."""

    def __init__(self):
        super().__init__()
        self.unknowns += (Unknown("speed_factor_ratio", 0.5, 2.0, 1.0, "log", "any", "tied"),)

    def predict(self, values, records):
        values = {
            **values,
            "launch_speed_m_per_s": values["launch_speed_m_per_s"] * values["speed_factor_ratio"],
        }
        return super().predict(values, records)


def test_parameters_only_the_product_of_which_matters_warn():
    result = engine.fit(_Tied(), synthetic.synthetic_records(), progress=False)
    assert result.uncertainties["launch_speed_m_per_s"] is None
    assert result.uncertainties["speed_factor_ratio"] is None
    assert result.uncertainties["launch_angle_rad"] is not None
    assert any(
        "launch_speed_m_per_s, speed_factor_ratio are not separately identifiable" in w
        for w in result.warnings
    )
    product = result.values["launch_speed_m_per_s"] * result.values["speed_factor_ratio"]
    assert product == pytest.approx(7.0, rel=1e-6)


@pytest.mark.slow
def test_a_problems_default_fitted_set_is_what_a_plain_fit_fits():
    """`default_fitted` (softjump.fit.problem): names=None fits those; named ones still win."""
    problem = synthetic.ProjectileProblem()
    problem.default_fitted = ("launch_speed_m_per_s",)
    records = synthetic.synthetic_records(angle_rad=0.6)
    result = engine.fit(problem, records, progress=False)
    assert result.fitted == ("launch_speed_m_per_s",) and result.values["launch_angle_rad"] == 0.6
    both = engine.fit(problem, records, names=list(TRUE), progress=False)
    assert both.fitted == tuple(TRUE)


@pytest.mark.slow  # every robot's records, simulations included (~80 s on 2 loaded cores)
def test_the_committed_validation_page_is_current():
    """docs/validation.md is what `softjump validate --out docs/validation.md` writes now."""
    page = validate_page.default_page()
    assert page.read_text() == validate_page.render_page(list(robots.ROBOTS))


def test_conditions_outside_the_model_fail_the_fit_and_are_listed_by_validate():
    records = synthetic.synthetic_records()
    low = parse_record(
        {**records[0].to_dict(), "id": "projectile/below", "conditions": {"launch_height_m": -1.0}},
        robot=synthetic.ROBOT,
    )
    with pytest.raises(RecordError, match="projectile/below.*conditions.launch_height_m"):
        engine.fit(synthetic.ProjectileProblem(), [*records, low], progress=False)
    rows = validate.validate("projectile", [low], problem=synthetic.ProjectileProblem())
    assert rows[0]["pass"] is None and "conditions.launch_height_m" in rows[0]["reason"]


def test_validate_names_a_stale_fit_and_takes_a_fit_file(tmp_path, registered, capsys):
    records = synthetic.synthetic_records()
    data, fit_file = _data_file(tmp_path, records), tmp_path / "fit.json"
    assert main(["fit", "projectile", "--data", str(data), "--out", str(fit_file), "--quiet"]) == 0
    argv = ["validate", "projectile", "--data", str(data), "--fit", str(fit_file), "--json"]
    capsys.readouterr()
    assert main(argv) == 0
    assert (
        json.loads(capsys.readouterr().out)["summary"]["projectile"]["calibration_passed_count"]
        == 8
    )
    changed = [
        parse_record({**records[0].to_dict(), "value": 4.0}, robot="projectile"),
        *records[1:],
    ]
    page = validate_page.render_page(
        ["projectile"], {"projectile": changed}, {"projectile": fit_file}
    )
    assert "**Stale**" in page and str(fit_file) in page
    assert main(["validate", "jumper", "bhsba", "--fit", str(fit_file)]) == 2


def test_write_fit_refuses_other_records_and_bench_help_runs(tmp_path):
    import subprocess
    import sys
    from pathlib import Path

    problem, records = synthetic.ProjectileProblem(), synthetic.synthetic_records()
    result = engine.fit(problem, records, progress=False)
    with pytest.raises(CalibrationError, match="fitted to other records"):
        fitfile.write_fit(result, problem, records[2:], path=tmp_path / "fit.json")
    assert not (tmp_path / "fit.json").exists()
    script = Path(__file__).resolve().parents[1] / "scripts" / "bench_fit.py"
    done = subprocess.run(
        [sys.executable, str(script), "--help"], check=False, capture_output=True, text=True
    )
    assert done.returncode == 0 and "--synthetic" in done.stdout
