"""MF-Tyre 5.2 steady state in one vectorised pass: inputs → :class:`MFResult`.

Order of work: USE_MODE mirroring (models.use_mode), validity ranges (models.limits),
pure slip (14)–(55), combined slip (56)–(82), moments (83)–(85), radius (4)–(6) and
relaxation lengths (88)–(89); then the low-load scale, mirroring of the outputs and the
Table 18 output mask. Inputs broadcast like numpy arrays; work that depends on the load
only keeps the load's shape.

The intermediates describe the point the formulas were evaluated at (``Fz_eval``,
``kappa_eval``, ``alpha_eval``, ``gamma_eval``: clipped, and mirrored for a negative
USE_MODE); only the six outputs carry the low-load scale Fz/FZMIN and the lift-off zero.

Large inputs are evaluated in blocks (models.blocks, shared with MF-MCTyre 1.1): the
same vectorised pass over cache-sized slices, with the intermediates computed when first
asked for; small inputs (every GUI curve) get everything from the one pass.
"""

from __future__ import annotations

from collections.abc import Collection
from functools import cache

import numpy as np

from models.blocks import BLOCK, add_evaluation_point, evaluate_points, pass_outputs
from models.fast_trig import cos_half_tan
from models.limits import apply_limits
from models.mf52 import aligning, combined, combined_moment, moments, pure_slip
from models.mf52.parameters import MF52Parameters
from models.mf52.radius import effective_rolling_radius
from models.mf52.relaxation import lateral_relaxation_length, longitudinal_relaxation_length
from models.result import OUTPUTS as ALL_OUTPUTS
from models.result import Clipped, MFResult, asked_outputs
from models.use_mode import UseMode, mirror_inputs

MODEL_NAME = "MF-Tyre 5.2"

__all__ = ["BLOCK", "MODEL_NAME", "evaluate", "intermediate_names"]

# Helpers of the combined modules that become outputs, not intermediates.
_OUTPUT_ALIASES = ("Fx_combined", "Fy_combined", "Mz_combined")

Arrays = dict[str, np.ndarray]


def evaluate(
    p: MF52Parameters,
    Fz,
    kappa,
    alpha,
    gamma,
    Vx=None,
    *,
    use_mode: int = 4,
    limits: bool = True,
    outputs: Collection[str] | None = None,
) -> MFResult:
    """Forces, moments and intermediates at (F_z, κ, α, γ, V_x), SI and radians.

    ``use_mode`` is a steady-state USE_MODE (Table 18; a dynamic one is reduced to its
    steady part, negative mirrors); ``limits`` switches the validity ranges on or off;
    ``outputs`` (None: all) computes only what the named outputs need (no intermediates).
    """
    return evaluate_points(
        _evaluate_arrays, p, Fz, kappa, alpha, gamma, p.LONGVL if Vx is None else Vx,
        use_mode=use_mode, limits=limits, model=MODEL_NAME, names=intermediate_names,
        outputs=asked_outputs(outputs),
    )


@cache
def intermediate_names(mode: UseMode) -> list[str]:
    """The intermediates a full pass gives in ``mode`` (from one evaluation at one point)."""
    p = MF52Parameters({"FNOMIN": 1.0, "UNLOADED_RADIUS": 1.0}, source="<names>")
    one = np.ones(1)
    return list(_evaluate_arrays(p, one, one, one, one, one, mode, True, full=True)[1])


def _evaluate_arrays(
    p: MF52Parameters,
    Fz: np.ndarray,
    kappa: np.ndarray,
    alpha: np.ndarray,
    gamma: np.ndarray,
    Vx: np.ndarray,
    mode: UseMode,
    limits: bool,
    *,
    full: bool,
    outputs: frozenset[str] | None = None,
) -> tuple[Arrays, Arrays, Clipped]:
    """One vectorised pass: outputs, intermediates and flags, with numpy broadcasting.

    ``full=False`` skips what only the intermediates need (and returns none of them);
    ``outputs`` (with ``full=False``) computes only what those outputs need: F_x for
    F_x and M_y (84), F_y for F_y and M_x (83), the aligning coefficients for M_z, and
    in combined slip M_z (76) needs both combined forces and K_x.
    """
    alpha_m, gamma_m = mirror_inputs(mode, alpha, gamma)
    lim = apply_limits(p.valid, Fz, kappa, alpha_m, gamma_m, enabled=limits)
    Fz_e, kappa_e, alpha_e, gamma_e = lim.Fz, lim.kappa, lim.alpha, lim.gamma
    want = ALL_OUTPUTS if full or outputs is None else outputs
    is_combined = mode.combined
    want_mz = "Mz" in want
    want_fx = "Fx" in want or "My" in want or (want_mz and is_combined)
    want_fy = "Fy" in want or "Mx" in want or want_mz

    dfz = pure_slip.load_increment(p, Fz_e)                                   # (14)
    lon = (pure_slip.longitudinal(p, Fz_e, dfz, kappa_e, gamma_e)             # (16)–(27)
           if want_fx else {})
    lat = pure_slip.lateral(p, Fz_e, dfz, alpha_e, gamma_e) if want_fy else {}  # (28)–(39)
    if want_mz:
        cos_alpha = cos_half_tan(alpha_e)
        coef = aligning.coefficients(p, Fz_e, dfz, alpha_e, gamma_e, lat)     # (43)–(54)
    pure_mz = (aligning.pure_aligning(coef, lat["Fy0"], cos_alpha)            # (41)
               if full or (want_mz and not is_combined) else {})
    cx = cy = cm = {}
    if full or is_combined:
        if want_fx:
            cx = combined.longitudinal(p, dfz, kappa_e, alpha_e, lon["Fx0"])  # (56)–(64)
        if want_fy:
            cy = combined.lateral(p, Fz_e, dfz, kappa_e, alpha_e, gamma_e,    # (65)–(75)
                                  lat["muy"], lat["Fy0"])
        if want_mz:
            cm = combined_moment.aligning_torque(                             # (76)–(82)
                p, dfz, kappa_e, gamma_e, cos_alpha, coef, lon["Kx"], lat["Ky"],
                cx["Fx_combined"], cy["Fy_combined"], cy["SVyk"],
            )
    forces: Arrays = {}
    if is_combined:
        if want_fx:
            forces["Fx"] = cx["Fx_combined"]
        if want_fy:
            forces["Fy"] = cy["Fy_combined"]
        if want_mz:
            forces["Mz"] = cm["Mz_combined"]
    else:  # modes 0–3: each output from its own pure-slip formula (t, M_zr of (42), (44))
        if want_fx:
            forces["Fx"] = lon["Fx0"]
        if want_fy:
            forces["Fy"] = lat["Fy0"]
        if want_mz:
            forces["Mz"] = pure_mz["Mz0"]
        if cm:
            cm = {**cm, "t": pure_mz["t0"], "Mzr": pure_mz["Mzr0"]}
    if "Mx" in want:
        forces["Mx"] = moments.overturning(p, Fz_e, gamma_e, forces["Fy"])    # (83)
    if "My" in want:
        forces["My"] = moments.rolling_resistance(p, Fz_e, forces["Fx"], Vx, lon["SVx"],
                                                  lon["Kx"], lon["SHx"])      # (84)

    values = pass_outputs(mode, lim, Fz, asked=None if full else outputs, **forces)
    if not full:
        return values, {}, lim.clipped

    intermediates: Arrays = {"dfz": dfz}
    for part in (lon, lat, coef, cx, cy, {"Mz0": pure_mz["Mz0"]}, cm):
        intermediates.update(part)
    for name in _OUTPUT_ALIASES:
        intermediates.pop(name, None)
    intermediates["Kz"] = aligning.aligning_stiffness(p, dfz, coef, lat["Ky"])  # (55)
    intermediates["Re"] = effective_rolling_radius(p, Fz_e)                  # (4)
    intermediates["sigma_kappa"] = longitudinal_relaxation_length(p, Fz_e, dfz)  # (88)
    intermediates["sigma_alpha"] = lateral_relaxation_length(p, Fz_e, gamma_e)  # (89)
    add_evaluation_point(mode, lim, intermediates)
    return values, intermediates, lim.clipped
