"""Model library of the Delft-Tyre Explorer: MF-Tyre 5.2, MF-MCTyre 1.1, SWIFT-Tyre 1.0.

``models.load_tyre(path) -> Tyre`` is the entry point; ``Tyre.evaluate`` returns an
:class:`MFResult`. The names are resolved on first use, so importing a leaf module such
as ``models.errors`` stays light and free of import cycles.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from models.result import MFResult
    from models.tyre import Tyre, load_tyre

_EXPORTS = {"load_tyre": "models.tyre", "Tyre": "models.tyre", "MFResult": "models.result"}

__all__ = ["MFResult", "Tyre", "load_tyre"]


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        import importlib

        return getattr(importlib.import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module 'models' has no attribute {name!r}")
