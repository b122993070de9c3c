"""MuJoCo warnings are captured per thread, so parallel runs (softjump sweep) keep their own."""

from __future__ import annotations

import threading

import mujoco
import numpy as np

from softjump import mujoco_warnings

_XML = '<mujoco><worldbody><body><freejoint/><geom size="0.1"/></body></worldbody></mujoco>'


def _warn(model: mujoco.MjModel) -> None:
    """Step a state with a NaN position: MuJoCo warns (and resets the state)."""
    data = mujoco.MjData(model)
    data.qpos[0] = np.nan
    mujoco.mj_step(model, data)


def test_each_thread_gets_its_own_warnings():
    model = mujoco.MjModel.from_xml_string(_XML)
    a_open, a_closed = threading.Event(), threading.Event()
    seen: dict[str, list[str]] = {}

    def a():
        with mujoco_warnings.captured() as messages:
            a_open.set()
            seen["a"] = messages
        a_closed.set()

    def b():
        a_open.wait()
        with mujoco_warnings.captured() as messages:
            a_closed.wait()  # A's capture has ended while B's is open
            _warn(model)
            seen["b"] = list(messages)

    threads = [threading.Thread(target=a), threading.Thread(target=b)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=30)
    assert seen["a"] == []
    assert len(seen["b"]) == 1 and "qpos" in seen["b"][0].lower()


def test_the_previous_handler_comes_back():
    model = mujoco.MjModel.from_xml_string(_XML)
    outside: list[str] = []
    mujoco.set_mju_user_warning(outside.append)
    try:
        with mujoco_warnings.captured() as inner:
            _warn(model)
        _warn(model)
    finally:
        mujoco.set_mju_user_warning(None)
    assert len(inner) == 1 and len(outside) == 1
