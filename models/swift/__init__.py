"""SWIFT-Tyre 1.0: effective road input, rigid-ring belt dynamics and a cleat-test rig.

- :class:`EffectiveRoad` (``road.py``): basic functions, basic curve, two-point follower
  (225)–(227), ``evaluate(x, Fz) -> (w, beta)`` and ``construction_at(x, Fz)``;
- :func:`simulate` (``simulate.py``): the rig, ``-> SwiftRun`` with ``.data`` and
  ``.to_csv``;
- :class:`SwiftParameters` (``parameters.py``): the file's rigid-ring data in SI;
  :func:`effective_q_v2`: the coefficient of |Ω̄| in (220) the model uses (the ruling on
  SWIFT-Tyre 1.0 files' Q_V2), to show beside the file's Q_V2.

Readings of what the manual leaves open follow docs/readings.md; each is a named
constant or function in the module that uses it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from models.swift.parameters import SwiftParameters, effective_q_v2
    from models.swift.road import Construction, EffectiveRoad
    from models.swift.simulate import SwiftRun, simulate

_EXPORTS = {
    "EffectiveRoad": "models.swift.road",
    "Construction": "models.swift.road",
    "SwiftParameters": "models.swift.parameters",
    "effective_q_v2": "models.swift.parameters",
    "SwiftRun": "models.swift.simulate",
    "simulate": "models.swift.simulate",
}
__all__ = ["Construction", "EffectiveRoad", "SwiftParameters", "SwiftRun", "effective_q_v2",
           "simulate"]


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        import importlib

        return getattr(importlib.import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module 'models.swift' has no attribute {name!r}")
