"""MF-Tyre 6.1/6.2 steady state in one vectorised pass: inputs → :class:`MFResult`.

Order of work (as MFeval's Solver, see models.mf6x.readings): mirroring for a negative
USE_MODE, validity ranges and low speed (models.mf6x.inputs), the basic quantities
(4.E1)–(4.E8), pure slip (4.E9)–(4.E30), aligning-torque coefficients (4.E31)–(4.E47),
combined slip (4.E50)–(4.E67), M_z (4.E71)–(4.E78), M_x (4.E69), M_y (A48); for the
intermediates also R_e, ω, the deflection and loaded radius (6.1 or 6.2), the contact
patch and the relaxation lengths. Then mirroring of the outputs and the output mask.

USE_MODE by the 6.x definition (:func:`parse_use_mode`): the units digit 0–5 selects the
outputs (5 = combined slip with turn slip), the tens (0–3: dynamics) and hundreds (road
contact) digits do not change the steady state; a negative value mirrors, as for 5.2.
Large inputs go in blocks as for 5.2 (models.blocks.in_blocks), the intermediates on
first access.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Collection
from dataclasses import dataclass
from functools import cache

import numpy as np

from models.blocks import BLOCK, add_evaluation_point, as_float, in_blocks
from models.limits import broadcast_clipped
from models.mf6x import aligning, combined, moments, pure_slip, radius, relaxation
from models.mf6x import turn_slip as ts
from models.mf6x.inputs import prepare_inputs
from models.mf6x.parameters import MF6Parameters
from models.mf6x.readings import any_true
from models.result import OUTPUTS, Clipped, MFResult, asked_outputs
from models.use_mode import UseMode, mask_outputs, mirror_inputs, mirror_outputs

MODEL_NAME = "MF-Tyre 6.x"

__all__ = ["MODEL_NAME", "Mode6", "evaluate", "intermediate_names", "parse_use_mode"]

_OUTPUT_ALIASES = ("Fx_combined", "Fy_combined", "Mz_combined")
# Intermediates of a GUI-sized evaluation computed only when first read (no plot of the
# GUI reads them): the loaded radius (the 6.2 solve is most of a full pass's cost), C_z
# and the contact patch; M_z0 of combined slip, K_z and the relaxation lengths.
LOADED_RADIUS_GROUP = ("rho", "Rl", "Cz", "a", "b")
DEFERRED = (*LOADED_RADIUS_GROUP, "t0", "Mzr0", "Mz0", "Kz", "sigma_kappa", "sigma_alpha")

Arrays = dict[str, np.ndarray]


@dataclass(frozen=True, slots=True)
class Mode6:
    """A 6.x USE_MODE taken apart: outputs and mirroring (``steady``), turn slip."""

    steady: UseMode
    turn_slip: bool


@cache
def parse_use_mode(use_mode: int, turn_slip: bool = False) -> Mode6:
    """The 6.x USE_MODE (e.g. 124: smooth road, nonlinear transient, combined slip).

    Units digit 0 Fz only, 1 Fx/My, 2 Fy/Mx/Mz, 3 uncombined, 4 combined, 5 combined +
    turn slip; tens 0–3 (steady, relaxation, nonlinear, rigid ring) and hundreds 0–5 (road
    contact) are dynamic or contact choices. A negative value mirrors (as for 5.2).
    Raises ValueError for any other value.
    """
    as_f = float(use_mode)
    if not as_f.is_integer():
        raise ValueError(f"USE_MODE must be an integer, not {use_mode!r}")
    value = int(as_f)
    units, tens, hundreds = abs(value) % 10, abs(value) // 10 % 10, abs(value) // 100
    if units > 5 or tens > 3 or hundreds > 5:
        raise ValueError(f"USE_MODE {value} is not an MF-Tyre 6.x use mode "
                         "(units 0–5, tens 0–3, hundreds 0–5)")
    steady = UseMode(mode=min(units, 4), mirrored=value < 0)
    return Mode6(steady=steady, turn_slip=turn_slip or units == 5)


def evaluate(
    prepared: MF6Parameters,
    Fz,
    kappa,
    alpha,
    gamma,
    Vx=None,
    *,
    p=None,
    phit=None,
    use_mode: int = 4,
    limits: bool = True,
    turn_slip: bool = False,
    outputs: Collection[str] | None = None,
) -> MFResult:
    """Forces, moments and intermediates at (F_z, κ, α, γ, V_x, p, φ_t), SI and radians.

    ``p`` (keyword, Pa; None: INFLPRES) is the inflation pressure, ``phit`` (1/m; None: 0)
    the turn slip, used with ``turn_slip=True`` or USE_MODE 5. ``outputs`` (None: all six
    and the intermediates): only the named outputs, computed from what they need, each
    equal to its value in the full evaluation (no intermediates).
    """
    asked = asked_outputs(outputs)
    prm = prepared
    mode = parse_use_mode(int(use_mode) if float(use_mode).is_integer() else use_mode,
                          bool(turn_slip))
    pres = as_float(prm.INFLPRES if p is None else p)
    if any_true(~(pres > 0.0)):
        raise ValueError("the inflation pressure must be positive (Pa)")
    inputs = [as_float(Fz), as_float(kappa), as_float(alpha), as_float(gamma),
              as_float(prm.LONGVL if Vx is None else Vx), pres,
              as_float(0.0 if phit is None else phit)]
    shape = np.broadcast_shapes(*(x.shape for x in inputs))
    steady_mode = mode.steady.value
    if asked is not None:
        if math.prod(shape) <= BLOCK:
            Fz_a, kappa_a, alpha_a, gamma_a, Vx_a, p_a, phit_a = inputs
            values, _, clipped = _evaluate_arrays(
                prm, Fz_a, kappa_a, alpha_a, gamma_a, Vx_a, p_a, phit_a, mode, limits,
                full=False, outputs=asked)
        else:
            flat = [x if x.ndim == 0 else np.broadcast_to(x, shape).reshape(-1)
                    for x in inputs]
            values, _, clipped = in_blocks(_evaluate_arrays, prm, flat, shape, mode, limits,
                                           full=False, outputs=asked)
        values = {k: np.broadcast_to(v, shape) if np.shape(v) != shape else v
                  for k, v in values.items()}
        return MFResult(values, {}, clipped=broadcast_clipped(clipped, shape), asked=asked,
                        shape=shape, use_mode=steady_mode, model=MODEL_NAME)
    if math.prod(shape) <= BLOCK:
        Fz_a, kappa_a, alpha_a, gamma_a, Vx_a, p_a, phit_a = inputs
        deferred: list[Callable[[], Arrays]] = []
        outputs, intermediates, clipped = _evaluate_arrays(
            prm, Fz_a, kappa_a, alpha_a, gamma_a, Vx_a, p_a, phit_a, mode, limits, full=True,
            deferred=deferred)
        outputs = {k: np.broadcast_to(v, shape) if np.shape(v) != shape else v
                   for k, v in outputs.items()}
        # DEFERRED (the loaded radius, M_z0, K_z, σ …) when first read: no plot reads them
        return MFResult(outputs, intermediates, clipped=broadcast_clipped(clipped, shape),
                        names=intermediate_names(mode), compute_rest=deferred[0],
                        shape=shape, use_mode=steady_mode, model=MODEL_NAME)
    # Private copies (a caller reusing its arrays cannot change the lazy intermediates);
    # an input that is one number stays one number (V_x, p, φ_t often are).
    flat = [x.copy() if x.ndim == 0 else np.array(np.broadcast_to(x, shape).reshape(-1))
            for x in inputs]
    outputs, _, clipped = in_blocks(_evaluate_arrays, prm, flat, shape, mode, limits, full=False)
    outputs = {k: np.broadcast_to(v, shape) if np.shape(v) != shape else v
               for k, v in outputs.items()}
    clipped = broadcast_clipped(clipped, shape)

    def compute_rest() -> Arrays:
        return in_blocks(_evaluate_arrays, prm, flat, shape, mode, limits, full=True)[1]

    return MFResult(outputs, {}, clipped=clipped, names=intermediate_names(mode),
                    compute_rest=compute_rest, shape=shape, use_mode=steady_mode,
                    model=MODEL_NAME)


@cache
def intermediate_names(mode: Mode6) -> list[str]:
    """The intermediates a full pass gives in ``mode``."""
    p = MF6Parameters({"FNOMIN": 4000.0, "UNLOADED_RADIUS": 0.3, "NOMPRES": 2e5,
                       "VERTICAL_STIFFNESS": 2e5}, source="<names>")
    one = np.ones(1)
    return list(_evaluate_arrays(p, one, one, one, one, one, one * 2e5, one, mode, True,
                                 full=True)[1])


def _evaluate_arrays(p: MF6Parameters, Fz, kappa, alpha, gamma, Vx, pres, phit,
                     mode: Mode6, limits: bool, *, full: bool,
                     deferred: list[Callable[[], Arrays]] | None = None,
                     outputs: frozenset[str] | None = None,
                     ) -> tuple[Arrays, Arrays, Clipped]:
    """One vectorised pass: outputs, intermediates (``full``) and flags.

    ``outputs`` (with ``full=False``): only those outputs and what they need (F_x for
    F_x and M_y, F_y for F_y and M_x, in combined slip both and K_x for M_z).

    With a ``deferred`` list (and ``full``), the :data:`DEFERRED` intermediates are left
    out and a function computing them is appended to the list instead (M_z0 only in
    combined slip, where it is not an output)."""
    asked = outputs
    steady = mode.steady
    alpha_m, gamma_m = mirror_inputs(steady, alpha, gamma)
    phit_m = -phit if steady.mirrored else phit                              # reading 15
    inp = prepare_inputs(p, Fz, kappa, alpha_m, gamma_m, Vx, pres, phit_m, limits)
    b = pure_slip.basic(p, inp.Fz, inp.kappa, inp.alpha, inp.gamma, Vx, inp.p, limits,
                        inp.smooth)                                          # (4.E1)–(4.E8)
    radii = None
    spin = None
    if mode.turn_slip:
        radii = radius.effective_rolling_radius(p, inp.Fz_raw, inp.kappa_raw, Vx, b.dpi)
        spin = ts.spin(p, inp.Fz, b.dfz, inp.alpha, inp.gamma, Vx, radii[2], inp.phit)
    want = OUTPUTS if full or asked is None else asked
    combined_slip = steady.combined
    want_mz = "Mz" in want
    want_fx = "Fx" in want or "My" in want or (want_mz and combined_slip)
    want_fy = "Fy" in want or "Mx" in want or want_mz
    lon = pure_slip.longitudinal(p, b, spin) if want_fx else {}             # (4.E9)–(4.E18)
    lat: Arrays = {}
    if want_fy:
        base = pure_slip.lateral_base(p, b)
        lat = pure_slip.lateral(p, b, b.gamma, spin, base)                   # (4.E19)–(4.E30)
    if want_mz:
        lat0 = pure_slip.lateral(p, b, 0.0, None, base, force_only=True)     # F_y0(γ = 0)
        lat0_spin = pure_slip.lateral(p, b, 0.0, spin, base) if spin is not None else lat0
    cx = (combined.longitudinal(p, b, lon["Fx0"])                            # (4.E50)–(4.E57)
          if want_fx and (combined_slip or full) else {})
    # G_yκ also enters the turn-slip ζ7, ζ8 of M_z in every mode
    need_cy = want_fy and (combined_slip or full or (want_mz and spin is not None))
    cy = (combined.lateral(p, b, lat["muy"], lat["Fy0"], lat["zeta2"])       # (4.E58)–(4.E67)
          if need_cy else {})
    if want_mz:
        coef = aligning.coefficients(p, b, inp.Fz_trail, lat, spin,
                                     cy.get("Gyk"))                         # (4.E34)–(4.E47)
    # M_z0 of combined slip is an intermediate only: deferred with the others
    pure_mz = (aligning.pure_aligning(coef, b, lat0["Fy0"])                  # (4.E31)
               if (want_mz and not combined_slip) or (full and deferred is None) else {})
    if want_mz and (combined_slip or full):
        cm = aligning.aligning_torque(p, b, coef, lon["Kx"], lat["Ky_prime"],
                                      cx["Fx_combined"], cy["Fy_combined"], lat0_spin["Fy0"],
                                      cy["Gyk"])                             # (4.E71)–(4.E78)
    else:
        cm = {}
    forces: Arrays = {}
    if combined_slip:
        parts = (("Fx", cx, "Fx_combined"), ("Fy", cy, "Fy_combined"), ("Mz", cm, "Mz_combined"))
    else:  # modes 0–3: each output from its pure-slip formula
        parts = (("Fx", lon, "Fx0"), ("Fy", lat, "Fy0"), ("Mz", pure_mz, "Mz0"))
        cm = {**cm, "t": pure_mz["t0"], "Mzr": pure_mz["Mzr0"]} if cm else cm
    for name, part, key in parts:
        if part:
            forces[name] = part[key]
    if "Mx" in want:
        forces["Mx"] = moments.overturning(p, inp.Fz, inp.gamma, forces["Fy"],
                                           b.dpi)                            # (4.E69)
    if "My" in want:
        forces["My"] = moments.rolling_resistance(p, inp.Fz_raw, forces["Fx"], Vx,
                                                  inp.kappa_raw, inp.gamma, inp.p)  # (A48)
    if "Fz" in want:
        forces["Fz"] = inp.Fz_raw
    outputs = {name: forces[name] for name in OUTPUTS if name in want}
    if full:
        if radii is None:
            radii = radius.effective_rolling_radius(p, inp.Fz_raw, inp.kappa_raw, inp.Vx,
                                                    b.dpi)
        Romega, omega = radii[1], radii[2]
        Fx, Fy = forces["Fx"], forces["Fy"]  # the model's (not yet mirrored or masked)

        def late() -> Arrays:
            out = _loaded_radius_group(p, inp, b, Fx, Fy, omega, Romega)
            if not pure_mz:
                out.update(aligning.pure_aligning(coef, b, lat0["Fy0"]))    # (4.E31)
            out["Kz"] = aligning.aligning_stiffness(coef, b, lat["Ky"])
            out["sigma_kappa"] = relaxation.longitudinal_relaxation_length(p, lon["Kx"],
                                                                           b.dfz, b.dpi)
            out["sigma_alpha"] = relaxation.lateral_relaxation_length(p, lat["Ky"], b.dfz,
                                                                      b.dpi)
            return out

        if deferred is None:
            now = late()
        else:
            now = {}

            def deferred_part() -> Arrays:
                out = late()
                mirror_outputs(steady, out)  # M_z0, M_zr0 (as add_evaluation_point below)
                return out

            deferred.append(deferred_part)
        intermediates = _intermediates(b, inp, lon, lat, lat0, cx, cy, coef, pure_mz, cm,
                                       spin, radii, now)
        add_evaluation_point(steady, inp, intermediates)  # type: ignore[arg-type]
    else:
        intermediates = {}
    mirror_outputs(steady, outputs)
    mask_outputs(steady, outputs)
    return outputs, intermediates, inp.clipped


def _intermediates(b, inp, lon, lat, lat0, cx, cy, coef, pure_mz, cm, spin, radii,
                   late: Arrays) -> Arrays:
    """The intermediates of a full pass in their order, with those of :data:`DEFERRED`
    that ``late`` holds (all of them, or none when they are deferred)."""
    out: Arrays = {"dfz": b.dfz, "dpi": b.dpi, "p_eval": inp.p, "p_clipped": inp.p_clipped,
                   "cos_alpha_prime": b.cos_alpha_p}
    pure = pure_mz or {k: late[k] for k in ("t0", "Mzr0", "Mz0") if k in late}
    for part in (lon, lat, coef, cx, cy, {"Fy0_gamma0": lat0["Fy0"]}, pure, cm):
        out.update(part)
    for name in _OUTPUT_ALIASES:
        out.pop(name, None)
    out.pop("zeta2", None)
    if "Kz" in late:
        out["Kz"] = late["Kz"]
    Re, Romega, omega = radii
    out.update(Re=Re, R_omega=Romega, omega=omega)
    out.update({k: late[k] for k in (*LOADED_RADIUS_GROUP, "sigma_kappa", "sigma_alpha")
                if k in late})
    if spin is not None:
        out.update(phi=spin.phi, phit_eval=spin.phit, eps_gamma=spin.eps_gamma)
    return out


def _loaded_radius_group(p: MF6Parameters, inp, b, Fx, Fy, omega, Romega) -> Arrays:
    """The :data:`LOADED_RADIUS_GROUP`: ρ and R_l (6.1 deflection or the 6.2 solve), C_z,
    the contact patch a, b."""
    if p.is_62:
        Rl, rho = radius.loaded_radius_62(p, inp.Fz_raw, inp.gamma, Fx, Fy, omega, Romega,
                                          b.dpi)
    else:
        rho = radius.deflection_61(p, inp.Fz_trail, Fx, Fy, omega, b.dpi)
        Rl = np.maximum(Romega - rho, 0.0)
    Cz0 = radius.vertical_stiffness(p, b.dpi)
    with np.errstate(divide="ignore", invalid="ignore"):
        Cz = np.where(rho > 1e-9, inp.Fz_raw / rho, Cz0)  # at F_z → 0: C_z of (5)
    a, half_width = radius.contact_patch(p, inp.Fz_raw, b.dpi)
    return {"rho": rho, "Rl": Rl, "Cz": Cz, "a": a, "b": half_width}
