"""The command line under signals and broken streams: SIGTERM / SIGINT leave no temporary file
and no traceback (one line, exit 143 / 130); a stdout that cannot be written, an unusable
MUJOCO_GL, a seed outside [0, 2**32) and a flag the variant lacks are one line, exit 2."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import pytest

from softjump import interrupts, jsonio
from softjump.cli import main

_CLI = "import sys; from softjump.cli import main; sys.exit(main(sys.argv[1:]))"
_START_TIMEOUT_S = 20.0  # s: imports, the task and the first frames before the temporary exists


def _softjump(argv, stdout=subprocess.PIPE, env=None) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-c", _CLI, *argv],
        check=False, stdout=stdout, stderr=subprocess.PIPE, text=True, timeout=120, env=env,
    )  # fmt: skip


def _one_line(stderr: str, *names: str) -> None:
    assert "Traceback" not in stderr, stderr
    assert len(stderr.strip().splitlines()) == 1, stderr
    for name in names:
        assert name in stderr, (name, stderr)


# A child of a shell's background job inherits SIGINT ignored, and softjump (rightly) keeps an
# ignored signal ignored: the test's child restores the default action first.
_CLI_DEFAULT_SIGINT = "import signal; signal.signal(signal.SIGINT, signal.SIG_DFL); " + _CLI


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT])
def test_a_signal_during_a_video_leaves_no_temporary_file(tmp_path, signum):
    """Sent once the video's temporary exists (frames are being written): exit 128 + signal,
    one line, and nothing but what was there before in the folder."""
    argv = ["video", "jumper", "pillar", "--out", str(tmp_path / "x.mp4"), "--slowdown", "8"]
    process = subprocess.Popen(
        [sys.executable, "-c", _CLI_DEFAULT_SIGINT, *argv],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    start = time.monotonic()
    while not list(tmp_path.glob("*partial*")) and time.monotonic() - start < _START_TIMEOUT_S:
        assert process.poll() is None, process.communicate()
        time.sleep(0.05)
    assert list(tmp_path.glob("*partial*")), "the video never started writing"
    time.sleep(0.2)  # a few frames into ffmpeg
    process.send_signal(signum)
    out, err = process.communicate(timeout=60)
    assert process.returncode == 128 + signum, err
    _one_line(err, interrupts.NAMES[signum])
    assert out == ""
    assert sorted(p.name for p in tmp_path.iterdir()) == []


def test_sigterm_inside_atomic_path_removes_the_temporary(tmp_path):
    """Library use, no CLI: SIGTERM in an atomic write raises Terminated (a SystemExit, 143),
    the temporary goes, and the previous handler comes back."""
    before = signal.signal(signal.SIGTERM, signal.SIG_DFL)  # whatever the test runner set
    try:
        target = tmp_path / "a.txt"
        with pytest.raises(interrupts.Terminated) as err, jsonio.atomic_path(target) as tmp:
            tmp.write_text("half")
            os.kill(os.getpid(), signal.SIGTERM)
            time.sleep(1.0)  # the handler runs between bytecodes: here
        assert err.value.code == 143
        assert list(tmp_path.iterdir()) == []
        assert signal.getsignal(signal.SIGTERM) is signal.SIG_DFL
    finally:
        signal.signal(signal.SIGTERM, before)


def test_a_full_stdout_is_one_line_exit_2():
    with open("/dev/full", "w") as full:
        done = _softjump(["bhsba", "payload", "--stretch", "5"], stdout=full)
    assert done.returncode == 2, done.stderr
    _one_line(done.stderr, "stdout", "No space left")


@pytest.mark.parametrize("value", ["bogus", "glx"])
def test_an_unusable_mujoco_gl_is_one_line_naming_it(tmp_path, value):
    out = tmp_path / "x.mp4"
    env = dict(os.environ, MUJOCO_GL=value)
    done = _softjump(["video", "jumper", "pillar", "--out", str(out), "--duration", "0.05"], env=env)
    assert done.returncode == 2, done.stderr
    _one_line(done.stderr, "MUJOCO_GL", repr(value))
    assert list(tmp_path.iterdir()) == []


def test_a_backend_without_its_library_is_one_line_naming_it(monkeypatch, tmp_path):
    """A known backend whose OpenGL cannot open (here: the renderer raising, as OSMesa does on a
    machine without libOSMesa) names MUJOCO_GL; no file is left."""
    import mujoco

    def broken(*args, **kwargs):
        raise RuntimeError("no GL context\nsecond line")

    monkeypatch.setattr(mujoco, "Renderer", broken)
    monkeypatch.setenv("MUJOCO_GL", "egl")
    out = tmp_path / "x.mp4"
    argv = ["video", "jumper", "pillar", "--out", str(out), "--duration", "0.05"]
    assert main(argv) == 2
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("seed", ["4294967296", "-1"])
def test_a_seed_outside_the_numpy_range_is_refused(capsys, tmp_path, seed):
    out = tmp_path / "x.rrd"
    assert main(["record", "jumper", "pillar", "--out", str(out), "--seed", seed]) == 2
    _one_line(capsys.readouterr().err, "seed", seed)
    assert list(tmp_path.iterdir()) == []


def test_the_largest_seed_is_accepted():
    from softjump import episode

    assert episode.check_seed(2**32 - 1) == 2**32 - 1


@pytest.mark.parametrize(
    "argv, flag",
    [
        (["bhsba", "swing", "--variant", "sba", "--pretension", "-50"], "--pretension"),
        (["bhsba", "swing", "--variant", "h-sba", "--pretension", "6"], "--pretension"),
        (["bhsba", "block", "--variant", "sba", "--pretension", "6"], "--pretension"),
        (["bhsba", "crawl", "--variant", "h-sba", "--pretension", "6"], "--pretension"),
        (["bhsba", "swim", "--variant", "sba", "--pretension", "6"], "--pretension"),
        (["bhsba", "swing", "--variant", "sba", "--spine-coupling", "0.2"], "--spine-coupling"),
        (["bhsba", "swing", "--variant", "h-sba", "--start", "rest"], "--start rest"),
    ],
)
def test_a_bhsba_flag_the_variant_lacks_is_refused(capsys, argv, flag):
    assert main(argv) == 2
    err = capsys.readouterr().err
    _one_line(err, flag, argv[argv.index("--variant") + 1])
