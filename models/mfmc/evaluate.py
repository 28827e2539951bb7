"""MF-MCTyre 1.1 steady state in one vectorised pass: inputs → :class:`MFResult`.

Same order of work and the same shared layers as MF-Tyre 5.2 (models.mf52.evaluate):
USE_MODE mirroring (models.use_mode, Table 40 = Table 18), validity ranges
(models.limits), pure slip (115)–(157), combined slip (158)–(184), moments (185)–(186),
radius (103) and relaxation lengths (189)–(190); then the low-load scale, mirroring of the
outputs and the Table 40 output mask. Large inputs run in blocks (models.blocks).

Where an MF-MCTyre equation has the MF-Tyre 5.2 form, the 5.2 function is called with
the MC coefficients; what MF-MCTyre adds is named at the call (equation numbers).
"""

from __future__ import annotations

from collections.abc import Collection, Mapping
from functools import cache

import numpy as np

from models.blocks import add_evaluation_point, evaluate_points, pass_outputs
from models.fast_trig import cos_half_tan
from models.limits import apply_limits
from models.mf52 import combined
from models.mf52.aligning import pure_aligning  # (143)–(146) ≡ (41)–(44), F_y at γ = 0
from models.mf52.combined_moment import aligning_torque  # (178)–(184) ≡ (76)–(82)
from models.mf52.moments import overturning, rolling_resistance  # (185) ≡ (83); (186)
from models.mf52.radius import effective_rolling_radius  # (103)–(105) ≡ (4)–(6)
from models.mfmc import aligning, lateral, longitudinal
from models.mfmc.params import Prepared, load_increment, prepare
from models.mfmc.relaxation import lateral_relaxation_length, longitudinal_relaxation_length
from models.result import OUTPUTS as ALL_OUTPUTS
from models.result import MFResult, asked_outputs
from models.use_mode import UseMode, mirror_inputs

MODEL_NAME = "MF-MCTyre 1.1"

# Combined slip (158)–(177) is (56)–(75) plus: r_Bx3·γ² in B_xα (161) and r_By4·γ² in
# B_yκ (170); E_xα ≤ 1 as printed in (164) (E_yκ (173) has no limit, as printed); S_Vyκ
# scaled by λ_Fyκ = LKYKA (175), Table 29. Reading: γ enters (161), (170), (176) and
# (182) unscaled (not γ·λγ), as printed, like (74) and (80) of MF-Tyre 5.2.
COMBINED = combined.CombinedTerms(camber_in_B=True, limit_Exa=True, kappa_induced_scale="LKYKA")

# Helpers of the combined modules that become outputs, not intermediates.
_OUTPUT_ALIASES = ("Fx_combined", "Fy_combined", "Mz_combined")


def evaluate(
    params: Mapping[str, float] | Prepared,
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

    ``params``: flat SI parameters or :func:`models.mfmc.prepare`'s result (faster when
    called often). ``use_mode``: a USE_MODE of Table 40 (its dynamic part is ignored here,
    negative mirrors); ``limits`` switches the validity ranges on or off; ``outputs``
    (None: all) computes only what the named outputs need (no intermediates).
    """
    p = prepare(params)
    return evaluate_points(
        _evaluate_block, p, Fz, kappa, alpha, gamma, p.LONGVL if Vx is None else Vx,
        use_mode=use_mode, limits=limits, model=MODEL_NAME, names=intermediate_names,
        outputs=asked_outputs(outputs),
    )


@cache
def intermediate_names(mode: UseMode) -> list[str]:
    """The intermediates a full evaluation gives in ``mode`` (from one point)."""
    p = prepare({"FNOMIN": 1.0, "UNLOADED_RADIUS": 1.0})
    one = np.ones(1)
    return list(_evaluate_block(p, one, one, one, one, one, mode, True, full=True)[1])


def _evaluate_block(p, Fz, kappa, alpha, gamma, Vx, mode, limits, *, full,
                    outputs: frozenset[str] | None = None):
    """One vectorised pass: (outputs, intermediates, flags), numpy broadcasting.

    ``full=False`` skips what only the intermediates need (and returns none of them);
    ``outputs`` (with ``full=False``) computes only what those outputs need (as in
    models.mf52.evaluate: F_x for F_x, M_y; F_y for F_y, M_x; M_z in combined slip both).
    """
    alpha_m, gamma_m = mirror_inputs(mode, alpha, gamma)
    lim = apply_limits(p.valid, Fz, kappa, alpha_m, gamma_m, enabled=limits)
    Fz_e, kappa_e, alpha_e, gamma_e = lim.Fz, lim.kappa, lim.alpha, lim.gamma
    is_combined = mode.combined
    want = ALL_OUTPUTS if full or outputs is None else outputs
    want_mz = "Mz" in want
    want_fx = "Fx" in want or "My" in want or (want_mz and is_combined)
    want_fy = "Fy" in want or "Mx" in want or want_mz

    dfz = load_increment(p, Fz_e)  # (113)
    if want_fx:
        lon = longitudinal.pure(p, Fz_e, dfz, kappa_e, gamma_e)  # (115)–(126), S_Hx (125)
    if want_fy:
        lat = lateral.pure(p, Fz_e, dfz, alpha_e, gamma_e)  # (127)–(141)
    if want_mz:
        lat0 = lateral.pure_at_zero_camber(p, Fz_e, dfz, alpha_e)  # F_y0,γ=0 of (143), (180)
        cos_alpha = cos_half_tan(alpha_e)
        coef = aligning.coefficients(p, Fz_e, dfz, alpha_e, gamma_e)  # (145)–(156)
    if full or (want_mz and not is_combined):
        pure_mz = pure_aligning(coef, lat0["Fy0"], cos_alpha)  # (143) with t (144), M_zr (146)
    if full or is_combined:
        if want_fx:
            cx = combined.longitudinal(p, dfz, kappa_e, alpha_e, lon["Fx0"], gamma_e,
                                       COMBINED)  # (158)–(166)
        if want_fy:
            cy = combined.lateral(p, Fz_e, dfz, kappa_e, alpha_e, gamma_e, lat["muy"],
                                  lat["Fy0"], COMBINED)  # (167)–(177)
    if (full or is_combined) and want_mz:
        # (180): F'_y = F_y − S_Vyκ at γ = 0, i.e. F_y0,γ=0·G_yκ,γ=0 (r_By4 term gone).
        Gyk0 = cy["Gyk"]
        if p.RBY4 != 0.0:
            Gyk0 = combined.lateral_weighting(p, dfz, kappa_e, alpha_e, 0.0, COMBINED)["Gyk"]
        # (178) with (179), (181)–(184). Reading: K_y in (183)–(184) is the K_y of (135)
        # with camber (as printed), not the γ = 0 one of the trail's force.
        cm = aligning_torque(
            p, dfz, kappa_e, gamma_e, cos_alpha, coef, lon["Kx"], lat["Ky"],
            cx["Fx_combined"], cy["Fy_combined"], cy["SVyk"], Fy_prime=lat0["Fy0"] * Gyk0,
        )
        Mz_combined = cm.pop("Mz_combined")
    forces: dict[str, np.ndarray] = {}
    if is_combined:  # (158), (167), (178)
        if want_fx:
            forces["Fx"] = cx["Fx_combined"]
        if want_fy:
            forces["Fy"] = cy["Fy_combined"]
        if want_mz:
            forces["Mz"] = Mz_combined
    else:  # modes 0–3: each output from its own pure-slip formula; the combined
        # intermediates (as MF-Tyre 5.2 gives them) stay, t and M_zr are the pure ones
        if want_fx:
            forces["Fx"] = lon["Fx0"]
        if want_fy:
            forces["Fy"] = lat["Fy0"]
        if want_mz:
            forces["Mz"] = pure_mz["Mz0"]
            cm = {**(cm if full else {}), "t": pure_mz["t0"], "Mzr": pure_mz["Mzr0"]}
    if "Mx" in want:
        forces["Mx"] = overturning(p, Fz_e, gamma_e, forces["Fy"])  # (185)
    if "My" in want:
        # (186) is (84) without the (85) fallback: S_Hx (125) already carries the
        # resistance.
        forces["My"] = rolling_resistance(p, Fz_e, forces["Fx"], Vx, lon["SVx"], lon["Kx"],
                                          lon["SHx"], fallback_85=False)

    outputs = pass_outputs(mode, lim, Fz, asked=None if full else outputs, **forces)
    if not full:
        return outputs, {}, lim.clipped

    intermediates: dict[str, np.ndarray] = {"dfz": dfz}
    for piece in (lon, lat, coef, cx, cy):
        intermediates.update(piece)
    for name in _OUTPUT_ALIASES:
        intermediates.pop(name, None)
    intermediates.update(
        Fy0_gamma0=lat0["Fy0"], Ky_gamma0=lat0["Ky"], **pure_mz,
        # (157), reading: K_z = −D_t·K_y,γ=0: t at α = 0 is D_t (S_Ht = 0 (153)), and K_y
        # is that of the force the trail acts on, F_y0 at γ = 0 (143).
        Kz=-coef["Dt"] * lat0["Ky"],
    )  # fmt: skip
    intermediates.update(cm)
    intermediates["Re"] = effective_rolling_radius(p, Fz_e)  # (103)
    intermediates["sigma_kappa"] = longitudinal_relaxation_length(p, Fz_e, dfz)  # (189)
    intermediates["sigma_alpha"] = lateral_relaxation_length(p, Fz_e, gamma_e)  # (190)
    add_evaluation_point(mode, lim, intermediates)  # mirrors Fy0_gamma0, Mzr0, s too
    return outputs, {name: np.asarray(v) for name, v in intermediates.items()}, lim.clipped
