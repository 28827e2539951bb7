"""Fitting Magic Formula parameters to measured data by least squares.

``fit(tyre, data, mode="pure-fy")`` (or ``params=[...]``, or ``lambdas=True``) returns a
:class:`FitResult` with the fitted tyre, its edits and a report; see ``models.fit.solver``
for the solver and ``models.fit.modes`` for the modes and their default parameters.
"""

from models.fit.modes import MODES, ORDER, FitMode
from models.fit.problem import build_problem
from models.fit.solver import (
    FitCancelledError,
    FitProgress,
    FitReport,
    FitResult,
    FittedParameter,
    fit,
)

__all__ = ["MODES", "ORDER", "FitCancelledError", "FitMode", "FitProgress", "FitReport",
           "FitResult", "FittedParameter", "build_problem", "fit"]
