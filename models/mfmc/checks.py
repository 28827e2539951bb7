"""Checks of an MF-MCTyre 1.1 data set that the manual states as conditions.

They live in the one checker, :func:`models.param_checks.mc11_conditions` (the model's
registry entry names it); :func:`check_parameters` is that function, kept under the name
this package has always exported. The Tyre layer adds its warnings to ``Tyre.warnings`` on
load; none of them stops an evaluation.
"""

from __future__ import annotations

from models.param_checks import mc11_conditions as check_parameters

__all__ = ["check_parameters"]
