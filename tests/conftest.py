"""Test-session set-up: the suite renders headless through EGL (Mesa llvmpipe on CPU machines).

MuJoCo reads MUJOCO_GL once, when `mujoco` is first imported; pytest imports this file before
any test module, so every rendering test (tests/test_render.py, tests/test_replay.py) gets EGL
whatever display the shell has. osmesa does not work on these machines.
"""

import os

os.environ["MUJOCO_GL"] = "egl"
