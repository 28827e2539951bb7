"""MF-MCTyre 1.1 steady state in one vectorised pass: inputs → :class:`MFResult`.

Same order of work and the same shared layers as MF-Tyre 5.2 (models.mf52.evaluate):
USE_MODE mirroring (models.use_mode, Table 40 = Table 18), validity ranges
(models.limits), pure slip (115)–(157), combined slip (158)–(184), moments (185)–(186),
radius (103) and relaxation lengths (189)–(190); then the low-load scale, mirroring of the
outputs and the Table 40 output mask.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from functools import cache

import numpy as np

from models.fast_trig import cos_half_tan
from models.limits import apply_limits, broadcast_clipped
from models.magic import nonzero
from models.mf52.aligning import residual_torque, trail  # (144)/(179), (146)/(181)
from models.mf52.combined_moment import equivalent_slip_angle  # (183)–(184)
from models.mf52.radius import effective_rolling_radius  # (103)–(105)
from models.mfmc import aligning, lateral, longitudinal
from models.mfmc.moments import overturning, rolling_resistance
from models.mfmc.params import Prepared, load_increment, prepare
from models.mfmc.relaxation import lateral_relaxation_length, longitudinal_relaxation_length
from models.result import Clipped, MFResult
from models.use_mode import UseMode, mask_outputs, mirror_inputs, mirror_outputs, parse_use_mode

MODEL_NAME = "MF-MCTyre 1.1"


def _as_float(x) -> np.ndarray:
    return np.asarray(x, dtype=np.float64)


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
) -> MFResult:
    """Forces, moments and intermediates at (F_z, κ, α, γ, V_x), SI and radians.

    ``params``: flat SI parameters or :func:`models.mfmc.prepare`'s result (faster when
    called often). ``use_mode``: a USE_MODE of Table 40 (its dynamic part is ignored here,
    negative mirrors); ``limits`` switches the validity ranges on or off.
    """
    p = prepare(params)
    Fz, kappa, alpha, gamma = _as_float(Fz), _as_float(kappa), _as_float(alpha), _as_float(gamma)
    Vx = _as_float(p.LONGVL if Vx is None else Vx)
    shape = np.broadcast_shapes(Fz.shape, kappa.shape, alpha.shape, gamma.shape, Vx.shape)
    mode = parse_use_mode(use_mode)
    common = {"shape": shape, "use_mode": mode.value, "model": MODEL_NAME}
    if math.prod(shape) <= CHUNK:
        outputs, intermediates, clipped = _evaluate_block(
            p, Fz, kappa, alpha, gamma, Vx, mode, limits, full=True
        )
        return MFResult(outputs, intermediates, clipped=broadcast_clipped(clipped, shape),
                        **common)  # fmt: skip
    # Large inputs: the outputs now, the intermediates on first access (from a private
    # copy of the inputs, so a caller reusing its arrays cannot change them).
    flat = [np.array(np.broadcast_to(x, shape).reshape(-1)) for x in (Fz, kappa, alpha, gamma, Vx)]
    outputs, _, clipped = _evaluate_chunked(p, flat, shape, mode, limits, full=False)

    def compute_rest() -> dict[str, np.ndarray]:
        return _evaluate_chunked(p, flat, shape, mode, limits, full=True)[1]

    return MFResult(outputs, {}, clipped=clipped, names=intermediate_names(mode),
                    compute_rest=compute_rest, **common)  # fmt: skip


# Large evaluations run in slices of this many points: the formulas' temporaries then stay
# in cache and in the allocator's pool instead of each being a fresh, page-faulted block
# of memory, which costs more than the arithmetic on it.
CHUNK = 65536


@cache
def intermediate_names(mode: UseMode) -> list[str]:
    """The intermediates a full evaluation gives in ``mode`` (from one point)."""
    p = prepare({"FNOMIN": 1.0, "UNLOADED_RADIUS": 1.0})
    one = np.ones(1)
    return list(_evaluate_block(p, one, one, one, one, one, mode, True, full=True)[1])


def _evaluate_chunked(p, flat, shape, mode, limits, *, full):
    """:func:`_evaluate_block` slice by slice over the flattened broadcast inputs.

    Every input is a full slice here, so a quantity that is 0-d in a slice depends on the
    parameters only and is kept once; every other one is written into a full array.
    """
    n = math.prod(shape)
    results: list[dict[str, np.ndarray]] = [{}, {}, {}]
    for start in range(0, n, CHUNK):
        part = slice(start, min(start + CHUNK, n))
        pieces = _evaluate_block(p, *(x[part] for x in flat), mode, limits, full=full)
        pieces = (pieces[0], pieces[1], pieces[2].as_dict())
        for target, piece in zip(results, pieces, strict=True):
            for name, value in piece.items():
                if start == 0:
                    if np.ndim(value) == 0:
                        target[name] = value
                        continue
                    target[name] = np.empty(n, dtype=np.result_type(value))
                if np.ndim(target[name]):
                    target[name][part] = value
    outputs, intermediates, flags = (
        {k: (v.reshape(shape) if np.ndim(v) else v) for k, v in result.items()}
        for result in results
    )
    return outputs, intermediates, Clipped(**flags)


def _evaluate_block(p, Fz, kappa, alpha, gamma, Vx, mode, limits, *, full):
    """One vectorised pass: (outputs, intermediates, flags), numpy broadcasting.

    ``full=False`` skips what only the intermediates need (and returns none of them).
    """
    alpha_m, gamma_m = mirror_inputs(mode, alpha, gamma)
    lim = apply_limits(p.valid, Fz, kappa, alpha_m, gamma_m, enabled=limits)
    Fz_e, kappa_e, alpha_e, gamma_e = lim.Fz, lim.kappa, lim.alpha, lim.gamma
    combined = mode.combined

    dfz = load_increment(p, Fz_e)  # (113)
    lon = longitudinal.pure(p, Fz_e, dfz, kappa_e, gamma_e)  # (115)–(126)
    lat = lateral.pure(p, Fz_e, dfz, alpha_e, gamma_e)  # (127)–(141)
    lat0 = lateral.pure_at_zero_camber(p, Fz_e, dfz, alpha_e)  # F_y0,γ=0 of (143), (180)
    cos_alpha = cos_half_tan(alpha_e)
    coef = aligning.coefficients(p, Fz_e, dfz, alpha_e, gamma_e)  # (145)–(156)
    if full or not combined:
        t0 = trail(coef, coef["alpha_t"], cos_alpha)  # (144)
        Mzr0 = residual_torque(coef, coef["alpha_r"], cos_alpha)  # (146)
        Mz0 = -t0 * lat0["Fy0"] + Mzr0  # (143)
    if full or combined:
        cx = longitudinal.weighting(p, dfz, kappa_e, alpha_e, gamma_e)  # (159)–(166)
        cy = lateral.weighting(p, dfz, kappa_e, alpha_e, gamma_e)  # (169)–(177)
        ky = lateral.kappa_induced(p, Fz_e, dfz, lat["muy"], kappa_e, alpha_e, gamma_e)
    if combined:
        Fx = lon["Fx0"] * cx["Gxa"]  # (158)
        Fy = lat["Fy0"] * cy["Gyk"] + ky["SVyk"]  # (167)
        # (180): F'_y = F_y − S_Vyκ at γ = 0, i.e. F_y0,γ=0·G_yκ,γ=0 (r_By4 term gone).
        Gyk0 = cy["Gyk"]
        if p.RBY4 != 0.0:
            Gyk0 = lateral.weighting(p, dfz, kappa_e, alpha_e, 0.0)["Gyk"]
        Fy_prime = lat0["Fy0"] * Gyk0
        ratio_kappa = lon["Kx"] / nonzero(lat["Ky"]) * kappa_e
        ratio_kappa_sq = ratio_kappa * ratio_kappa
        alpha_t_eq = equivalent_slip_angle(coef["alpha_t"], ratio_kappa_sq)  # (183)
        alpha_r_eq = equivalent_slip_angle(coef["alpha_r"], ratio_kappa_sq)  # (184)
        t = trail(coef, alpha_t_eq, cos_alpha)  # (179)
        Mzr = residual_torque(coef, alpha_r_eq, cos_alpha)  # (181)
        s = aligning.moment_arm(p, Fy, dfz, gamma_e)  # (182)
        Mz = -t * Fy_prime + Mzr + s * Fx  # (178)
        cm = {
            "alpha_t_eq": alpha_t_eq, "alpha_r_eq": alpha_r_eq,
            "t": t, "Mzr": Mzr, "Fy_prime": Fy_prime, "s": s,
        }  # fmt: skip
    else:  # modes 0–3: each output from its own pure-slip formula
        Fx, Fy, Mz = lon["Fx0"], lat["Fy0"], Mz0
        cm = {"t": t0, "Mzr": Mzr0}
    Mx = overturning(p, Fz_e, gamma_e, Fy)  # (185)
    My = rolling_resistance(p, Fz_e, Fx, Vx)  # (186)

    outputs = {"Fx": Fx, "Fy": Fy, "Mx": Mx, "My": My, "Mz": Mz}
    if not (np.ndim(lim.scale) == 0 and lim.scale == 1.0):  # below FZMIN, lift-off
        outputs = {name: value * lim.scale for name, value in outputs.items()}
    outputs["Fz"] = np.maximum(Fz, 0.0)
    mirror_outputs(mode, outputs)
    mask_outputs(mode, outputs)
    if not full:
        return outputs, {}, lim.clipped

    intermediates: dict[str, np.ndarray] = {"dfz": dfz}
    for piece in (lon, lat, coef, cx, cy, ky):
        intermediates.update(piece)
    intermediates.update(
        Fy0_gamma0=lat0["Fy0"], Ky_gamma0=lat0["Ky"], t0=t0, Mzr0=Mzr0, Mz0=Mz0,
        Kz=-coef["Dt"] * lat0["Ky"],  # (157): t at α = 0 is D_t; K_y of the trail's force
    )  # fmt: skip
    intermediates.update(cm)
    intermediates["Re"] = effective_rolling_radius(p, Fz_e)  # (103)
    intermediates["sigma_kappa"] = longitudinal_relaxation_length(p, Fz_e, dfz)  # (189)
    intermediates["sigma_alpha"] = lateral_relaxation_length(p, Fz_e, gamma_e)  # (190)
    intermediates["Fz_eval"] = Fz_e
    intermediates["kappa_eval"] = kappa_e
    intermediates["alpha_eval"] = alpha_e
    intermediates["gamma_eval"] = gamma_e
    mirror_outputs(mode, intermediates)  # Fy0_gamma0, Mzr0, s too (models.use_mode)
    return outputs, {name: np.asarray(v) for name, v in intermediates.items()}, lim.clipped
