"""MF-Tyre 6.1 and 6.2 steady state (Pacejka 2012 §4.3, Besselink et al. 2010), vectorised,
following TNO's implementation where MFeval documents a departure (models.mf6x.readings).

``prepare(params)`` builds the parameter set once; ``evaluate(prepared, Fz, kappa, alpha,
gamma, Vx=None, *, p=None, phit=None, use_mode=4, limits=True, turn_slip=False)`` returns
an :class:`models.result.MFResult`; ``relaxation_lengths`` gives σ_κ, σ_α.
"""

from __future__ import annotations

from collections.abc import Mapping

from models.mf6x import radius
from models.mf6x.evaluate import MODEL_NAME, evaluate, parse_use_mode
from models.mf6x.parameters import MF6Parameters
from models.mf6x.relaxation import (
    lateral_relaxation_length,
    longitudinal_relaxation_length,
    relaxation_lengths,
)


def prepare(params: Mapping[str, float], *, source: str = "<parameters>") -> MF6Parameters:
    """The fast parameter set of :func:`evaluate`, built once from flat SI parameters."""
    return MF6Parameters.from_mapping(params, source=source)


def prepare_edit(prepared: MF6Parameters, changed: Mapping[str, float]
                 ) -> MF6Parameters | None:
    """``prepared`` with the values ``changed`` (SI), or None: build it with prepare()."""
    return prepared.edited(changed)


__all__ = [
    "MODEL_NAME",
    "MF6Parameters",
    "evaluate",
    "lateral_relaxation_length",
    "longitudinal_relaxation_length",
    "parse_use_mode",
    "prepare",
    "prepare_edit",
    "radius",
    "relaxation_lengths",
]
