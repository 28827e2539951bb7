"""MF-Tyre 5.2 steady state (manual eqs. (1)–(89)), vectorised.

``prepare(params)`` builds the parameter set once; ``evaluate(prepared, Fz, kappa, alpha,
gamma, Vx=None, use_mode=4, limits=True)`` returns an :class:`models.result.MFResult`.
"""

from __future__ import annotations

from collections.abc import Mapping

from models.mf52.evaluate import MODEL_NAME, evaluate
from models.mf52.parameters import MF52Parameters


def prepare(params: Mapping[str, float], *, source: str = "<parameters>") -> MF52Parameters:
    """The fast parameter set of :func:`evaluate`, built once from flat SI parameters."""
    return MF52Parameters.from_mapping(params, source=source)


def prepare_edit(prepared: MF52Parameters, changed: Mapping[str, float]
                 ) -> MF52Parameters | None:
    """``prepared`` with the values ``changed`` (SI), or None: build it with prepare()."""
    return prepared.edited(changed)


__all__ = ["MODEL_NAME", "MF52Parameters", "evaluate", "prepare", "prepare_edit"]
