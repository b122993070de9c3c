"""Fit a robot's unknowns to measurement records (`softjump fit`); see `docs/records.md`.

`problem.Unknown` and `problem.FitProblem` are what a robot declares (registered in
`softjump.robots.FIT_PROBLEMS`); `engine.fit` fits them, `fitfile.write_fit` and `fitfile.check_fit`
write and check the fitted file. `synthetic.ProjectileProblem` is a closed-form example (tests, `scripts/bench_fit.py`).
"""

from softjump.fit.engine import FitResult, fit
from softjump.fit.fitfile import check_fit, write_fit
from softjump.fit.problem import FitProblem, Unknown

__all__ = ["FitProblem", "FitResult", "Unknown", "check_fit", "fit", "write_fit"]
