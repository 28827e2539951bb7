"""MF-MCTyre 1.1 (manual eqs. (99)–(198)): the Magic Formula for large camber, vectorised.

``prepare(params)`` builds the parameter set once; ``evaluate(prepared_or_params, Fz,
kappa, alpha, gamma, Vx=None, use_mode=4, limits=True)`` returns an
:class:`models.result.MFResult` with the MF-Tyre 5.2 intermediates plus the camber force
quantities ``Bgam, Cgam, Egam, Kgam``; ``check_parameters(params)`` lists the warnings a
data set deserves (C_y + C_γ < 2, …). The transient part (187)–(198) is models.transient.
"""

from __future__ import annotations

from models.mfmc.checks import check_parameters
from models.mfmc.evaluate import MODEL_NAME, evaluate
from models.mfmc.params import Prepared, prepare
from models.mfmc.vertical import compression, effective_rolling_radius, normal_load


def prepare_edit(prepared: Prepared, changed) -> Prepared | None:
    """``prepared`` with the values ``changed`` (SI), or None: build it with prepare()."""
    return prepared.edited(changed)


__all__ = [
    "MODEL_NAME",
    "Prepared",
    "check_parameters",
    "compression",
    "effective_rolling_radius",
    "evaluate",
    "normal_load",
    "prepare",
    "prepare_edit",
]
