"""dm_control's own suite test (`dm_control/suite/suite_test.py`, installed with dm_control), run
against `softjump.suite`: names on every model element, two cameras, specs before the first
reset, deterministic seeds, randomised initial states, no constant observation elements,
`flat_observation`, observations that do not share memory, reward colours, [-1, 1] actions.

The installed file is executed with `dm_control.suite` pointing at `softjump.suite`; no line of it
is copied here.
"""

from __future__ import annotations

import importlib.util
import sys

import dm_control
import pytest

import softjump.suite


def _load_suite_test():
    import dm_control.suite as dm_suite

    path = dm_suite.__file__.replace("__init__.py", "suite_test.py")
    spec = importlib.util.spec_from_file_location("softjump_dm_control_suite_test", path)
    module = importlib.util.module_from_spec(spec)
    saved = sys.modules["dm_control.suite"], dm_control.suite
    sys.modules["dm_control.suite"] = dm_control.suite = softjump.suite
    try:
        spec.loader.exec_module(module)
    finally:
        sys.modules["dm_control.suite"], dm_control.suite = saved
    return module


_SUITE_TEST = _load_suite_test()

SuiteTest = pytest.mark.slow(_SUITE_TEST.SuiteTest)
