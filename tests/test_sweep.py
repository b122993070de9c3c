"""`softjump sweep`: deterministic tables on any worker count, the robots' own numbers, bad input
exits 2 naming the value, atomic output, Ctrl-C keeps a named partial file, Ray gives the same."""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import threading
import time

import pytest

from softjump import experiments, parallel, sweep
from softjump.cli import main
from softjump.jumper import simulate_jump
from softjump.sweep import table

PRESSURES_KPA = "40:100:4"  # 40, 60, 80, 100 kPa


@pytest.fixture(scope="module")
def four_jumps() -> list[dict]:
    return sweep.run("jumper", "jump", [f"pressure={PRESSURES_KPA}"], workers=1).rows


def test_one_and_two_workers_give_the_same_table(four_jumps):
    two = sweep.run("jumper", "jump", [f"pressure={PRESSURES_KPA}"], workers=2).rows
    assert [r["index"] for r in two] == [0, 1, 2, 3]
    assert two == four_jumps


def test_processes_give_the_same_table(four_jumps):
    rows = sweep.run(
        "jumper", "jump", [f"pressure={PRESSURES_KPA}"], workers=2, backend="processes"
    )
    assert rows.rows == four_jumps


@pytest.mark.parametrize("workers", [1, 2])
def test_a_runs_own_batches_are_serial_on_local_threads(monkeypatch, workers):
    # `--workers 1` runs everything on one core (README "Benchmarks": the 1-vs-2 ratio).
    seen = []

    def run_point(robot, experiment, index, si_params):
        seen.append(parallel.default_workers())
        return {"index": index, "error": None}

    monkeypatch.setattr(experiments, "run_point", run_point)
    sweep.run("jumper", "jump", ["pressure=40,60"], workers=workers)
    assert seen == [1, 1]


def test_rows_are_simulate_jump_called_directly(four_jumps):
    assert [r["pressure_pa"] for r in four_jumps] == [40e3, 60e3, 80e3, 100e3]
    for row in four_jumps:
        direct = experiments.flatten(simulate_jump(row["pressure_pa"]).summary())
        assert row["error"] is None
        for key, value in direct.items():
            column = f"result_{key}" if key in ("pressure_pa", "mode") else key
            assert row[column] == value, key  # the same numbers, not close ones
    apex = [r["apex_height_m"] for r in four_jumps]
    assert apex == sorted(apex) and apex[0] < apex[-1]  # higher with pressure (README)


# Each experiment's row against its own CLI command's --json (flattened), same inputs.
CLI_CASES = [
    ("jumper", "jump", ["pressure=40"], ["jump", "--pressure", "40"]),
    ("bhsba", "swing", ["pressure=20", "variant=bh-sba"], ["bhsba", "swing", "--pressure", "20"]),
    (
        "fourchamber",
        "bend",
        ["chamber_1_pressure=60", "chamber_3_pressure=20"],
        ["fourchamber", "bend", "--pressures", "60", "0", "20", "0"],
    ),
    ("bhsba", "crawl", ["slope=2"], ["bhsba", "crawl", "--slope", "2"]),
]


@pytest.mark.parametrize(("robot", "name", "params", "argv"), CLI_CASES, ids=lambda c: str(c))
def test_a_row_holds_every_scalar_its_command_prints(robot, name, params, argv, capsys):
    [row] = sweep.run(robot, name, params, workers=1).rows
    assert main([*argv, "--json"]) == 0
    printed = experiments.flatten(json.loads(capsys.readouterr().out))
    inputs = experiments.EXPERIMENTS[(robot, name)].params
    assert printed, "the command printed no scalar"
    for key, value in printed.items():
        column = f"result_{key}" if key in inputs else key
        assert row[column] == value, key


def test_grid_is_the_product_in_flag_units_with_defaults():
    exp = experiments.get("bhsba", "crawl")
    points = sweep.grid.build(exp, ["pressure=10,30", "slope=-5:5:3"])
    assert len(points) == 6
    assert [p["pressure_pa"] for p in points] == [10e3] * 3 + [30e3] * 3
    assert points[0]["slope_rad"] == pytest.approx(-0.0872664626)  # 5 deg
    assert points[1]["slope_rad"] == 0.0
    assert {p["frequency_hz"] for p in points} == {3.2}  # the command's default
    assert {p["variant"] for p in points} == {"bh-sba"}


def test_list_file_gives_the_same_rows_as_params(tmp_path, four_jumps):
    listed = tmp_path / "points.csv"
    listed.write_text("pressure\n40\n60\n80\n100\n")
    rows = sweep.run("jumper", "jump", list_file=listed, workers=2).rows
    assert rows == four_jumps


def test_parquet_and_csv_read_back(tmp_path, four_jumps):
    out = tmp_path / "jump.parquet"
    main(["sweep", "jumper", "jump", f"--param=pressure={PRESSURES_KPA}", "--out", str(out)])
    assert table.read(out) == four_jumps
    csv_out = tmp_path / "jump.csv"
    main(["sweep", "jumper", "jump", f"--param=pressure={PRESSURES_KPA}", "--out", str(csv_out)])
    back = table.read(csv_out)
    assert [float(r["apex_height_m"]) for r in back] == [r["apex_height_m"] for r in four_jumps]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["jump.csv", "jump.parquet"]


def test_a_refused_run_is_a_row_with_its_error():
    rows = sweep.run("jumper", "jump", ["pressure=20,40"], workers=2).rows
    assert "below the snapping pressure" in rows[0]["error"]
    assert rows[0]["apex_height_m"] is None
    assert rows[1]["error"] is None and rows[1]["apex_height_m"] > 0.0


BAD = [
    (["robotx", "jump", "--param", "pressure=40"], "'robotx'"),
    (["jumper", "hop", "--param", "pressure=40"], "'hop'"),
    (["jumper", "jump", "--param", "psi=40"], "'psi'"),
    (["jumper", "jump"], "grid is empty"),
    (["jumper", "jump", "--param", "pressure=40:100"], "'pressure=40:100'"),
    (["jumper", "jump", "--param", "pressure=40:x:3"], "'x'"),
    (["jumper", "jump", "--param", "pressure=40:100:0"], "'0'"),
    (["jumper", "jump", "--param", "pressure=250"], "'250'"),
    (["jumper", "jump", "--param", "mode=slow"], "'slow'"),
    (["jumper", "jump", "--param", "pressure=40:100:20001"], "20001 runs"),
    (["jumper", "jump", "--param", "pressure=40", "--workers", "0"], "got 0"),
    (["jumper", "jump", "--param", "pressure=40", "--workers", "999"], "got 999"),
    (["jumper", "jump", "--param", "pressure=40", "--ray", "127.0.0.1:9"], "'127.0.0.1:9'"),
    (["jumper", "jump", "--param", "pressure=40", "--out", "/no/such/dir/x.parquet"], "/no/such"),
    (["jumper", "jump", "--param", "pressure=40", "--out", "x.xlsx"], "'x.xlsx'"),
    (["jumper", "jump", "--param", "pressure=40", "--backend", "warp"], "warp"),
]


@pytest.mark.parametrize(("argv", "named"), BAD, ids=[" ".join(a) for a, _ in BAD])
def test_bad_input_exits_2_naming_the_value(argv, named, capsys):
    assert main(["sweep", *argv, "--no-progress"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and named in err[0], err


def test_a_large_grid_runs_with_yes_only(monkeypatch):
    monkeypatch.setattr(sweep.grid, "MAX_RUNS", 3)
    exp = experiments.get("jumper", "jump")
    with pytest.raises(sweep.grid.InputError, match="4 runs"):
        sweep.grid.build(exp, [f"pressure={PRESSURES_KPA}"])
    assert len(sweep.grid.build(exp, [f"pressure={PRESSURES_KPA}"], allow_large=True)) == 4


def test_a_failed_write_leaves_no_file(tmp_path, cli_under_file_limit):
    out = tmp_path / "jump.csv"
    argv = ["sweep", "jumper", "jump", "--param=pressure=40:100:2", "--no-progress"]
    done = cli_under_file_limit([*argv, "--out", str(out)], limit_bytes=200)
    assert done.returncode == 2, done.stderr
    assert "error" in done.stderr
    assert list(tmp_path.iterdir()) == []  # neither the table nor its temporary file


def _sweep_process(argv: list[str], cwd) -> subprocess.Popen:
    # A child of a shell's background job inherits SIGINT ignored, and softjump keeps an ignored
    # signal ignored (tests/test_cli_signals.py): the child restores the default action first.
    code = (
        "import signal, sys; signal.signal(signal.SIGINT, signal.SIG_DFL); "
        "from softjump.cli import main; sys.exit(main(sys.argv[1:]))"
    )
    return subprocess.Popen(
        [sys.executable, "-c", code, *argv],
        cwd=cwd,
        stderr=subprocess.PIPE,
        stdout=subprocess.DEVNULL,
        text=True,
    )


@pytest.mark.parametrize(
    "how",
    [
        ["--workers=1"],
        # Spawning two interpreters: 9 s on quiet cores, 28 s on busy ones.
        pytest.param(["--workers=2", "--backend=processes"], marks=pytest.mark.slow),
    ],
)
def test_ctrl_c_keeps_the_finished_rows_in_a_named_partial_file(tmp_path, how):
    out = tmp_path / "jump.parquet"
    argv = ["sweep", "jumper", "jump", "--param=pressure=40:160:60", *how]
    proc = _sweep_process([*argv, "--out", str(out)], tmp_path)
    seen: list[str] = []
    reader = threading.Thread(target=lambda: seen.extend(iter(lambda: proc.stderr.read(1), "")))
    reader.start()
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and not re.search(r"\b([3-9]|\d\d)/60\b", "".join(seen)):
        time.sleep(0.05)
    proc.send_signal(signal.SIGINT)
    rc = proc.wait(timeout=60)
    reader.join(timeout=10)
    stderr = "".join(seen)
    partial = tmp_path / "jump.partial.csv"
    assert rc == 130, stderr
    assert str(partial) in stderr
    assert not out.exists()
    rows = table.read(partial)
    assert 3 <= len(rows) < 60
    indices = [int(r["index"]) for r in rows]
    assert indices == sorted(set(indices))  # grid order, each run once
    if how == ["--workers=1"]:
        assert indices == list(range(len(rows)))  # one worker: the first runs
    assert [p.name for p in tmp_path.iterdir()] == ["jump.partial.csv"]


@pytest.fixture
def local_ray():
    ray = pytest.importorskip("ray")
    ray.init(address="local", num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield ray
    ray.shutdown()


def test_ray_gives_the_same_table(local_ray, four_jumps):
    result = sweep.run("jumper", "jump", [f"pressure={PRESSURES_KPA}"], backend="ray")
    assert local_ray.is_initialized()  # the sweep used the test's cluster, left it running
    assert result.rows == four_jumps


def test_a_ray_task_runs_its_own_batches_serially(monkeypatch):
    """A Ray task holds one CPU: the run inside it (a design's candidate batches) sees one
    thread, as in a local sweep's worker, not every core of the node (oversubscription)."""
    import concurrent.futures

    from softjump import experiments, parallel
    from softjump.sweep import backends

    monkeypatch.setattr(experiments, "run_point", lambda *_: parallel.default_workers())
    monkeypatch.delenv("SOFTJUMP_THREADS", raising=False)
    with concurrent.futures.ThreadPoolExecutor(1) as pool:  # a fresh thread, as a Ray worker's
        outside = pool.submit(parallel.default_workers).result()
        inside = pool.submit(backends._run_point_as_worker, "jumper", "jump", 0, {}).result()
    assert (outside, inside) == (parallel.default_workers(), 1)


def test_unknown_backend_is_named():
    with pytest.raises(sweep.InputError, match="'gpu'"):
        sweep.run("jumper", "jump", ["pressure=40"], backend="gpu")


@pytest.mark.skipif(os.cpu_count() is None, reason="needs os.cpu_count()")
def test_workers_default_is_every_core(capsys):
    assert main(["sweep", "jumper", "jump", "--param=pressure=60", "--no-progress", "--json"]) == 0
    printed = json.loads(capsys.readouterr().out)
    assert printed["workers"] == os.cpu_count()
    assert printed["runs"] == 1 and printed["rows"][0]["pressure_pa"] == 60e3


@pytest.mark.slow  # ~23 s: Ray's start-up on 2 shared cores
def test_cli_ray_without_address_starts_and_stops_a_local_ray(tmp_path, four_jumps):
    ray = pytest.importorskip("ray")
    out = tmp_path / "jump.parquet"
    argv = ["sweep", "jumper", "jump", f"--param=pressure={PRESSURES_KPA}", "--ray"]
    assert main([*argv, "--workers", "2", "--no-progress", "--out", str(out)]) == 0
    assert not ray.is_initialized()  # the sweep shut down the Ray it started
    assert table.read(out) == four_jumps


def test_the_committed_plot_table_is_a_fresh_sweep():
    from pathlib import Path

    committed = Path(__file__).resolve().parents[1] / "docs" / "sweep_jump.parquet"
    fresh = sweep.run("jumper", "jump", ["pressure=40:160:16"], workers=2).rows
    assert table.read(committed) == fresh  # rerun: python scripts/plot_sweep.py --run


@pytest.mark.parametrize(
    ("text", "named"),
    [("pressure\n", "has no rows"), ("psi\n40\n", "'psi'"), ("pressure\n40\nabc\n", "'abc'")],
)
def test_bad_list_files_exit_2_naming_the_value(tmp_path, capsys, text, named):
    listed = tmp_path / "points.csv"
    listed.write_text(text)
    assert main(["sweep", "jumper", "jump", "--list", str(listed), "--no-progress"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and named in err[0], err
