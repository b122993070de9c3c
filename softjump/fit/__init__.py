"""Fit a robot's unknowns to measurement records (`softjump fit`); see `docs/records.md`.

`problem.Unknown` and `problem.FitProblem` are what a robot declares (registered in
`softjump.robots.FIT_PROBLEMS`); `engine.fit`, `engine.write_fit` and `engine.check_fit` do the
rest. `synthetic.ProjectileProblem` is a closed-form example (tests, `scripts/bench_fit.py`).
"""

from softjump.fit.engine import FitResult, check_fit, fit, write_fit
from softjump.fit.problem import FitProblem, Unknown

__all__ = ["FitProblem", "FitResult", "Unknown", "check_fit", "fit", "write_fit"]
