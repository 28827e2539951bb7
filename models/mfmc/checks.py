"""Checks of an MF-MCTyre 1.1 data set that the manual states as conditions.

:func:`check_parameters` returns plain-language warnings (empty when all is well); the
Tyre layer adds them to ``Tyre.warnings`` on load. None of them stops an evaluation.
"""

from __future__ import annotations

from collections.abc import Mapping

from models.mfmc.params import Prepared, prepare


def check_parameters(
    params: Mapping[str, float] | Prepared, *, source: str | None = None
) -> list[str]:
    """Warnings for a data set that breaks a condition of the MF-MCTyre chapter.

    Each starts with ``source: `` when a file name is given. (A missing LONGVL is the Tyre
    layer's warning for every model, so it is not repeated here.)
    """
    p = prepare(params)
    warnings: list[str] = []
    Cy = p.PCY1 * p.LCY  # (131)
    Cgam = p.PCY2 * p.LCC  # (138)
    if not Cy + Cgam < 2.0:
        warnings.append(
            f"PCY1, PCY2: C_y + C_γ = PCY1·LCY + PCY2·LCC = {Cy:g} + {Cgam:g} = {Cy + Cgam:g}"
            " is not below 2 (129): the sine of (128) passes its peak, so at large slip"
            " angle and camber together the side force turns back and can change sign"
        )
    if Cgam == 0.0 and (p.PKY6 != 0.0 or p.PKY7 != 0.0):
        warnings.append(
            "PCY2: C_γ = PCY2·LCC = 0 (138) while the camber stiffness PKY6/PKY7 is not zero:"
            " the camber force of (128) vanishes"
        )
    if p.PEY5 * p.LEC > 1.0:
        warnings.append(
            f"PEY5: E_γ = PEY5·LEC = {p.PEY5 * p.LEC:g} exceeds 1 and is clipped to 1 (140)"
        )
    if not p.WIDTH > 0.0:
        warnings.append(
            "WIDTH: missing or not positive: the normal load from compression (99) needs"
            " the cross-section radius r_t = WIDTH/2"
        )
    return [f"{source}: {w}" for w in warnings] if source else warnings
