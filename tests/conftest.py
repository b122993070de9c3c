"""Test-session set-up: the suite renders headless through EGL (Mesa llvmpipe on CPU machines).

MuJoCo reads MUJOCO_GL once, when `mujoco` is first imported; pytest imports this file before
any test module, so every rendering test (tests/test_render.py, tests/test_replay.py) gets EGL
whatever display the shell has. osmesa does not work on these machines.
"""

import os
import subprocess
import sys

import pytest

os.environ["MUJOCO_GL"] = "egl"  # before any test module imports mujoco


@pytest.fixture
def cli_under_file_limit():
    """Run `softjump <argv>` in a child whose files may not grow past `limit_bytes` (as on a
    full disk); returns the CompletedProcess (text stderr)."""

    def run(argv: list[str], limit_bytes: int) -> subprocess.CompletedProcess:
        import resource

        def limit_file_size():
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, limit_bytes))

        code = "import sys; from softjump.cli import main; sys.exit(main(sys.argv[1:]))"
        # No .pyc or shader-cache writes: only the output file may hit the limit.
        env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1", MESA_SHADER_CACHE_DISABLE="true")
        return subprocess.run(
            [sys.executable, "-c", code, *argv],
            check=False,
            preexec_fn=limit_file_size,
            capture_output=True,
            text=True,
            env=env,
            timeout=300,
        )

    return run


@pytest.fixture
def reseal_calibration():
    """Write a calibration file's JSON `raw` (edited by a test) to `path` with fresh content
    hashes, as `softjump.calibration.write` would: for testing a loader's own checks behind
    the tamper check. Returns the path."""
    from softjump import calibration

    def reseal(raw: dict, path):
        fields = ("source", "generator", "solver_version", "inputs", "values", "curves", "notes")
        calibration.write(raw["robot"], raw["name"], **{k: raw[k] for k in fields}, path=path)
        return path

    return reseal


@pytest.fixture
def scripted_episode():
    """`run(domain, task, steps, seed)`: (reward, observation copies) of each control step of
    the task's scripted policy from a seeded reset."""

    def run(domain: str, task: str, steps: int, seed: int) -> list:
        from softjump import suite

        env = suite.load(domain, task, task_kwargs={"random": seed})
        policy = suite.policies(domain)[task](env)
        time_step, out = env.reset(), []
        for _ in range(steps):
            time_step = env.step(policy(time_step))
            out.append((time_step.reward, {k: v.copy() for k, v in time_step.observation.items()}))
        return out

    return run
