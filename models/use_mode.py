"""USE_MODE (Table 18): which outputs a steady-state evaluation gives, and mirroring.

- The steady-state part of a file's USE_MODE is its last digit with the sign kept:
  the +10 (relaxation) and +20 (rigid ring) parts are dynamic, so 24 → 4, −12 → −2.
- 0: Fz only; 1: Fx, My (pure longitudinal); 2: Fy, Mx, Mz (pure lateral);
  3: all six, each from its pure-slip formula; 4: all six, combined slip.
- A negative USE_MODE mirrors the tyre (note "USE_MODE"): the model is evaluated at −α,
  −γ and Fy, Mx, Mz change sign. The lateral intermediates that are themselves forces
  or yaw/roll moments built from Fy (:data:`MIRRORED`) are mirrored with them, and so is
  the moment arm s of Fx in Mz, so that Fy = Fy0·Gyk + SVyk, S_Vyκ = D_Vyκ·sin(…),
  Mz0 = −t·Fy0 + Mzr and Mz = −t·F'y + Mzr + s·Fx ((41)/(76), (143)/(178)) still hold
  in the mirrored result; the shape coefficients (B, C, D, E, K, S_H, S_Vy, t) stay those
  of the evaluation at (−α, −γ).
Shared by MF-Tyre 5.2 and MF-MCTyre 1.1.
"""

from __future__ import annotations

import contextlib
from dataclasses import dataclass

import numpy as np

STEADY_MODES = (0, 1, 2, 3, 4)

# Table 18: the outputs each steady-state mode delivers (Fz is always delivered).
OUTPUT_MASK: dict[int, frozenset[str]] = {
    0: frozenset({"Fz"}),
    1: frozenset({"Fx", "Fz", "My"}),
    2: frozenset({"Fy", "Fz", "Mx", "Mz"}),
    3: frozenset({"Fx", "Fy", "Fz", "Mx", "My", "Mz"}),
    4: frozenset({"Fx", "Fy", "Fz", "Mx", "My", "Mz"}),
}

# Negated for a mirrored tyre, outputs and intermediates alike (a name a model does not
# give is skipped): the lateral forces, F_y0 at γ = 0 of MF-MCTyre (143), (180), the
# κ-induced side force and its peak (73)–(74), F'_y (78), the yaw moments, and the arm s
# (80)/(182) (s·F_x is a yaw moment and s contains s_sz2·F_y).
MIRRORED = (
    "Fy", "Mx", "Mz",
    "Fy0", "Fy0_gamma0", "SVyk", "DVyk", "Fy_prime",
    "Mz0", "Mzr0", "Mzr", "s",
)  # fmt: skip


@dataclass(frozen=True, slots=True)
class UseMode:
    """A steady-state USE_MODE taken apart: ``mode`` in 0–4 and ``mirrored``."""

    mode: int
    mirrored: bool

    @property
    def value(self) -> int:
        return -self.mode if self.mirrored else self.mode

    @property
    def combined(self) -> bool:
        return self.mode == 4

    @property
    def outputs(self) -> frozenset[str]:
        return OUTPUT_MASK[self.mode]


def steady_state_part(use_mode: int) -> int:
    """24 → 4, −12 → −2, 3 → 3: the last digit, sign kept."""
    value = int(use_mode)
    reduced = abs(value) % 10
    return -reduced if value < 0 else reduced


def parse_use_mode(use_mode: int | float | str) -> UseMode:
    """A USE_MODE (steady or with its dynamic part) as a :class:`UseMode`.

    Raises ``ValueError`` for values outside Table 18 (e.g. 5, 7, 2.5).
    """
    parsed = _PARSED_INTS.get(use_mode) if type(use_mode) is int else None
    if parsed is not None:  # every evaluation parses its mode: the valid ints are kept
        return parsed
    return _parse(use_mode)


def _parse(use_mode: int | float | str) -> UseMode:
    try:
        as_float = float(use_mode)
    except (TypeError, ValueError):
        raise ValueError(f"USE_MODE must be an integer, not {use_mode!r}") from None
    if not as_float.is_integer():
        raise ValueError(f"USE_MODE must be an integer, not {use_mode!r}")
    value = int(as_float)
    if abs(value) // 10 not in (0, 1, 2):
        raise ValueError(f"USE_MODE {value} is not in Table 18 (0–4, +10 transient, +20 SWIFT)")
    steady = steady_state_part(value)
    if abs(steady) not in STEADY_MODES:
        raise ValueError(f"USE_MODE {value}: steady-state part {abs(steady)} is not in 0–4")
    return UseMode(mode=abs(steady), mirrored=value < 0)


def _valid_ints() -> dict[int, UseMode]:
    parsed = {}
    for value in range(-29, 30):
        with contextlib.suppress(ValueError):  # not in Table 18
            parsed[value] = _parse(value)
    return parsed


_PARSED_INTS = _valid_ints()  # the same UseMode objects parse_use_mode gives (frozen)


def mirror_inputs(mode: UseMode, alpha: np.ndarray, gamma: np.ndarray):
    """(−α, −γ) for a mirrored tyre, else the inputs unchanged."""
    if mode.mirrored:
        return -alpha, -gamma
    return alpha, gamma


def mirror_outputs(mode: UseMode, values: dict[str, np.ndarray]) -> None:
    """Negate the lateral quantities of a mirrored evaluation, in place of the dict."""
    if not mode.mirrored:
        return
    for name in MIRRORED:
        if name in values:
            values[name] = -values[name]


def mask_outputs(mode: UseMode, outputs: dict[str, np.ndarray]) -> None:
    """Zero the outputs Table 18 does not deliver in this mode, in place of the dict."""
    for name in outputs:
        if name not in mode.outputs:
            outputs[name] = np.zeros_like(outputs[name])
