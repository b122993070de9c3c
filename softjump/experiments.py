"""The experiments a sweep can run: `(robot, experiment) -> Experiment`, each a robot's public API.

Every `run(**si_params)` calls the functions its CLI command calls (`softjump jump`, `softjump
design pillar`, `softjump bhsba swing|crawl`, `softjump fourchamber bend`) and returns the dict that
command's `--json` prints; `flatten` turns it into one table row of scalars.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable
from typing import Any, NamedTuple

from softjump import jsonio, validation
from softjump.bhsba.params import (
    CRAWLER_PRETENSION_M,
    SEED_FREQUENCY_HZ,
    SEED_PRESSURE_PA,
    SEED_PRETENSION_M,
    VARIANTS,
)


class Param(NamedTuple):
    """One input: SI `unit` ("" for a choice), SI `default`, `bounds` and its CLI flag.

    `bounds` is (low, high) in SI, a zero-argument callable giving them (read from a
    calibration when first needed), a tuple of choices for a string input, or None (any
    finite number; the robot checks it). On the sweep's command line the input is named
    `flag` and given in `flag_unit`, the unit of the robot command's own flag.
    """

    unit: str
    default: Any
    bounds: Any
    flag: str
    flag_unit: str = ""

    @property
    def choices(self) -> tuple[str, ...] | None:
        return self.bounds if isinstance(self.bounds, tuple) and self.unit == "" else None

    def si_bounds(self) -> tuple[float, float] | None:
        if self.choices is not None or self.bounds is None:
            return None
        return self.bounds() if callable(self.bounds) else self.bounds


@dataclasses.dataclass(frozen=True)
class Experiment:
    """A named experiment: its inputs (SI names) and `run(**si_params) -> dict` (SI keys)."""

    name: str
    command: str  # the CLI command whose --json it reproduces
    params: dict[str, Param]
    run: Callable[..., dict]
    # Why MuJoCo Warp cannot run it today (README "GPU path"); None where it could.
    warp_blocker: str | None = None

    def defaults(self) -> dict[str, Any]:
        return {name: p.default for name, p in self.params.items()}


# --- jumper -----------------------------------------------------------------------------------


@functools.cache
def _jumper_max_pressure_pa() -> tuple[float, float]:
    from softjump.jumper import JumperParams

    return (0.0, JumperParams().max_pressure_pa)


def _jump(pressure_pa: float, mode: str) -> dict:
    """`softjump jump --pressure KPA --json` (preset) or `--quasi-static`; no trajectory."""
    from softjump.jumper import JumperParams, SnapModel, simulate_jump

    snap = SnapModel.load()
    if mode == "quasi_static":
        result = simulate_jump(mode="quasi_static", snap=snap)
    else:
        result = simulate_jump(pressure_pa, mode="preset", snap=snap)
    summary = result.summary()
    summary["calibration_source"] = snap.source
    if mode == "quasi_static":
        summary["inflation_time_s"] = snap.syringe_time_to_snap_s(JumperParams())
    return summary


def _design_pillar(distance_m: float, height_m: float) -> dict:
    """`softjump design pillar --distance MM --height MM --json`."""
    from softjump.jumper import design_pillar

    return design_pillar(distance_m, height_m).summary()


# --- bhsba ------------------------------------------------------------------------------------


@functools.cache
def _bhsba_max_pressure_pa() -> tuple[float, float]:
    from softjump.bhsba.params import BhsbaParams

    return (0.0, BhsbaParams().actuator.max_pressure_pa)


def _swing(variant: str, pretension_m: float, pressure_pa: float) -> dict:
    """`softjump bhsba swing --variant V --pretension MM --pressure KPA --json`."""
    from softjump.bhsba import experiment, swing
    from softjump.bhsba.params import BhsbaParams

    p = BhsbaParams(variant=variant, pretension_m=pretension_m, spine_coupling=None)
    return swing.swing_report(p, experiment.check_pressure(pressure_pa, p))


def _crawl(
    variant: str, pretension_m: float, pressure_pa: float, frequency_hz: float, slope_rad: float
) -> dict:
    """`softjump bhsba crawl --variant V --pretension MM --pressure KPA --frequency HZ --slope
    DEG --json` (2 s, directional feet: the command's defaults)."""
    from softjump.bhsba import crawl, experiment
    from softjump.bhsba.params import BhsbaParams

    p = BhsbaParams(variant=variant, pretension_m=pretension_m, spine_coupling=None)
    pressure_pa = experiment.check_pressure(pressure_pa, p)
    result = crawl.crawl(
        params=p, pressure_pa=pressure_pa, frequency_hz=frequency_hz, slope_rad=slope_rad,
        duration_s=2.0, feet="directional",
    )  # fmt: skip
    out = dict(result.__dict__)
    out["spine_coupling"] = p.effective_spine_coupling
    out["feet"] = "directional"
    out["climbs"] = (result.speed_m_per_s > 0.0) if slope_rad > 0.0 else None
    out["crawler_snap_pressure_pa"] = crawl.crawler_snap_pressure_pa(p) if p.has_spring else None
    return out


# --- fourchamber ------------------------------------------------------------------------------


@functools.cache
def _finger_max_pressure_pa() -> tuple[float, float]:
    from softjump.fourchamber.params import DEFAULT

    return (0.0, DEFAULT.max_pressure_pa)


def _bend(
    chamber_1_pressure_pa: float,
    chamber_2_pressure_pa: float,
    chamber_3_pressure_pa: float,
    chamber_4_pressure_pa: float,
) -> dict:
    """`softjump fourchamber bend --pressures KPA KPA KPA KPA --json` (model and simulation)."""
    from softjump.fourchamber import finger_rig

    p = [chamber_1_pressure_pa, chamber_2_pressure_pa, chamber_3_pressure_pa, chamber_4_pressure_pa]
    return finger_rig.bend_report(p)


# --- the registry -----------------------------------------------------------------------------

_PYTHON_DRIVER = (
    "its pneumatic driver is Python code stepped with every physics step (softjump/bhsba/driver.py)"
)
_BHSBA_COMMON = {
    "variant": Param("", "bh-sba", VARIANTS, "variant"),
    "pretension_m": Param("m", SEED_PRETENSION_M, None, "pretension", "mm"),
    "pressure_pa": Param("Pa", SEED_PRESSURE_PA, _bhsba_max_pressure_pa, "pressure", "kPa"),
}
_CHAMBER = Param("Pa", 0.0, _finger_max_pressure_pa, "", "kPa")

EXPERIMENTS: dict[tuple[str, str], Experiment] = {
    ("jumper", "jump"): Experiment(
        "jump",
        "softjump jump",
        {
            "pressure_pa": Param("Pa", 80.0e3, _jumper_max_pressure_pa, "pressure", "kPa"),
            "mode": Param("", "preset", ("preset", "quasi_static"), "mode"),
        },
        _jump,
        warp_blocker="the latch is released from Python at the snap (jumper/snap.advance)",
    ),
    ("jumper", "design_pillar"): Experiment(
        "design_pillar",
        "softjump design pillar",
        {
            "distance_m": Param("m", 0.08, (0.0, 0.5), "distance", "mm"),
            "height_m": Param("m", 0.13, (0.005, 0.5), "height", "mm"),
        },
        _design_pillar,
        warp_blocker="a bisection over whole jumps, each released from Python at the snap",
    ),
    ("bhsba", "swing"): Experiment(
        "swing", "softjump bhsba swing", dict(_BHSBA_COMMON), _swing, warp_blocker=_PYTHON_DRIVER
    ),
    ("bhsba", "crawl"): Experiment(
        "crawl",
        "softjump bhsba crawl",
        {
            **_BHSBA_COMMON,
            # Movie S4's crawler pretension: FITTED (the command's default, params.py).
            "pretension_m": Param("m", CRAWLER_PRETENSION_M, None, "pretension", "mm"),
            "frequency_hz": Param("Hz", SEED_FREQUENCY_HZ, (0.1, 20.0), "frequency", "Hz"),
            "slope_rad": Param("rad", 0.0, (-0.5, 0.5), "slope", "deg"),
        },
        _crawl,
        warp_blocker=_PYTHON_DRIVER + "; the directional pads are a Python callback",
    ),
    ("fourchamber", "bend"): Experiment(
        "bend",
        "softjump fourchamber bend",
        {
            f"chamber_{i}_pressure_pa": _CHAMBER._replace(flag=f"chamber_{i}_pressure")
            for i in range(1, 5)
        },
        _bend,
        warp_blocker="the chamber supply is stepped from Python (fourchamber/supply.py)",
    ),
}


def get(robot: str, experiment: str) -> Experiment:
    """The experiment `(robot, experiment)`; InputError naming the unknown one."""
    robots = sorted({r for r, _ in EXPERIMENTS})
    if robot not in robots:
        raise validation.InputError(f"unknown robot {robot!r}; known robots: {robots}")
    if (robot, experiment) not in EXPERIMENTS:
        known = sorted(e for r, e in EXPERIMENTS if r == robot)
        raise validation.InputError(
            f"unknown experiment {experiment!r} for robot {robot!r}; known: {known}"
        )
    return EXPERIMENTS[(robot, experiment)]


def flatten(result: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    """The scalar entries of a nested result, keys joined with `_`; lists and arrays dropped.

    Non-finite floats become None (as in --json); numpy scalars become Python ones.
    """
    flat: dict[str, Any] = {}
    for key, value in result.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            flat.update(flatten(value, f"{name}_"))
            continue
        value = jsonio.to_jsonable(value)
        if value is None or isinstance(value, (bool, int, float, str)):
            if isinstance(value, float) and not math.isfinite(value):
                value = None
            flat[name] = value
    return flat


def run_point(robot: str, experiment: str, index: int, si_params: dict[str, Any]) -> dict:
    """One table row: `index`, the inputs, the flattened results, `error` (None, or the
    InputError a run raised, e.g. a pressure under the snap). A result key equal to an input's
    name is stored as `result_<key>` (the jumper's quasi-static pressure is p_c, not its input).
    """
    exp = EXPERIMENTS[(robot, experiment)]
    row: dict[str, Any] = {"index": index, **si_params}
    try:
        flat = flatten(exp.run(**si_params))
        error = None
    except validation.InputError as err:
        flat, error = {}, str(err)
    for key, value in flat.items():
        row[f"result_{key}" if key in si_params or key in ("index", "error") else key] = value
    row["error"] = error
    return row
