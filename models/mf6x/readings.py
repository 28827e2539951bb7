"""Where MF-Tyre 6.x follows TNO's implementation (as MFeval documents it) and not the
printed equations. Each reading is one named constant or function, used where it applies;
the list (also in ARCHITECTURE.md):

1. EPS = 1e-6, added with the sign of the denominator (sgn 0 = +1) in B_x, B_y, K'_yα
   and V'_c (Pacejka 2012 (4.E6a)); MATLAB's sgn(0) = 0 elsewhere (:func:`sign0`).
2. A_μ = 1 in the digressive friction factor (4.E8): λ'_μ = λ*_μ (book suggests 10).
3. LMUV_DEFAULT = 0: λ_μV (4.E7) is 0 where the file has none (the 6.x files have none;
   MFeval ignores one, we use a file's LMUV).
4. α* = α, γ* = γ (TNO's choice; not tan α, sin γ of (4.E3)/(4.E4)); cos α' of
   (4.E6) is V_cx/V'_c, V'_c = V_c + ε, V_c = √(V_cx² + V_cy²), V_cy = tan α·|V_cx|.
5. Turn slip off: every ζ_i = 1 (ζ_0 = 1 too, book p. 178).
6. Low speed (limits on, |V_cx| ≤ VXLOW): κ·|V_cx|/VXLOW, α·(|V_cx| + |V_sy|)/VXLOW when
   that sum < VXLOW; S_Hx, S_Vx, S_Hy, S_Vy, S_Vyκ, t and M_zr of combined slip scaled by
   the smooth factor 1 − ½(1 + cos(π·V_cx/VXLOW)) (:func:`low_speed_factors`).
7. Backward speed: F_x0 and M_y change sign for V_cx < 0, M_zr through sgn(V_cx) in D_r.
8. Limits (on): α, γ, κ, p clipped; F_z clipped at FZMAX only; FZMIN enters through
   F_z = max(F_z, FZMIN) in D_t and D_r of M_z, through F_z·(F_z/FZMIN)² in M_x and
   F_z·(F_z/FZMIN) in M_y (those two also with limits off); E_x, E_y, E_t, E_xα, E_yκ
   and the turn-slip E_Hyφ ≤ 1 only with limits on (MFeval's calculateFx caps E_xα too).
9. D_t by the paper's (A60) (1 + q_Dz3·γ + q_Dz4·γ²), not |γ| of (4.E43); B_t by (A58)
   (q_Bz4·γ + q_Bz5·|γ|); α_eq by (A54)/(A55) arctan√(tan²α + (K_xκ/K'_yα)²κ²)·sgn α;
   s by (A56) with F_z0 (not F'_z0).
10. The trail t of combined slip (4.E73) is multiplied by λFz0 (TRAIL_TIMES_LFZO), its M_zr
    (4.E75) has no cos α'; F'_y (4.E74) = G_yκ·F_y0(γ = 0) with the G_yκ at the actual γ.
11. M_y by the paper's (A48) with F_z0 in front (not F_z of (4.E70)), negative for forward
    rolling; at low speed it is faded by sin(π/2·(κ + 1)/(VXLOW/|V_cx|)) for κ between the
    limits of :func:`rolling_low_speed`, and 0 at V_cx = 0.
12. M_x: the TNO equation-manual form (4.E69 plus q_sx12–14), which equals the draft
    paper's (49) term for term.
13. ω from the effective rolling radius by iteration (ω = (1 + κ)·V_cx/R_e); R_e (paper 7)
    with F_z/F_z0 (not the deflection); with limits on a turn slip φ_t is multiplied by
    cos α, reduced like κ at low speed and negated for V_cx < 0; V'_c of the spin (4.76)
    is ±VXLOW below VXLOW.
14. 6.1 deflection from the quadratic in ρ/R0 (book A3.3), solved in the form that stays
    finite for q_Fz2 = 0; 6.2 loaded radius: the equation-manual F_z(R_l) solved for R_l.
15. Mirroring (a negative USE_MODE, as for 5.2) negates α, γ and φ_t.

Turn slip only (models.mf6x.turn_slip), where MATLAB MFeval itself gives NaN or 0/0:

16. ZETA7_GUARD = 1e-15: ζ7 (4.100) = (2/π)·arccos of M_zφ90/max(|D_rφ|, ZETA7_GUARD)
    clamped to [−1, 1]; at φ_t = 0 (0/0, MATLAB NaN, so NaN M_z with turn slip on) ζ7 = 1.
17. MZP_INF_MIN = 1e-6: M_zφ∞ (4.95) kept ≥ 1e-6 (MATLAB replaces only negative values,
    which do not occur); differs only at F_z → 0, where MATLAB gives 0/0 in D_Drφ (4.94).
18. SHYP_AT_STANDSTILL = 0: S_Hyφ (4.80) is 0 where D_Hyφ (4.86) is 0 (V_cx = 0), not
    MATLAB's NaN.
19. With turn slip on, the F_y0(γ = 0) of combined M_z (4.E74) keeps the ζ2, ζ3, ζ4 of the
    full spin φ (MFeval Solver.calculateMz; the MFeval Julia port has no turn slip there).
"""

from __future__ import annotations

import numpy as np

EPS = 1e-6            # reading 1 (4.E6a)
A_MU = 1.0            # reading 2 (4.E8)
LMUV_DEFAULT = 0.0    # reading 3 (4.E7)
TRAIL_TIMES_LFZO = True  # reading 10

Array = np.ndarray

# The list above, one line each with the place in the code (module of models.mf6x, name),
# as ARCHITECTURE.md lists it (tests/test_mf6x_readings_listed.py keeps the two equal).
READINGS: tuple[tuple[int, str, str, str], ...] = (
    (1, "EPS = 1e-6 with the denominator's sign (sgn 0 = +1) in B_x, B_y, K'_yα, V'_c; "
        "MATLAB sgn elsewhere", "readings", "signed_eps"),
    (2, "A_μ = 1 in the digressive friction factor (4.E8)", "readings", "A_MU"),
    (3, "λ_μV (4.E7) is 0 where the file has none", "readings", "LMUV_DEFAULT"),
    (4, "α* = α, γ* = γ; cos α' = V_cx/V'_c (4.E6)", "pure_slip", "basic"),
    (5, "turn slip off: every ζ_i = 1 (ζ_0 too)", "pure_slip", "lateral"),
    (6, "low speed: κ, α reduced, the shifts, t and M_zr faded below VXLOW", "readings",
        "low_speed_factors"),
    (7, "backward speed: F_x0 and M_y change sign, M_zr through sgn(V_cx) in D_r",
        "pure_slip", "longitudinal"),
    (8, "limits: α, γ, κ, p clipped, F_z at FZMAX only, FZMIN in D_t, D_r, M_x, M_y; "
        "the E ≤ 1 with limits on", "inputs", "prepare_inputs"),
    (9, "D_t (A60), B_t (A58), α_eq (A54)/(A55), s (A56) of the paper",
        "aligning", "coefficients"),
    (10, "combined trail t (4.E73) times λFz0, M_zr (4.E75) without cos α'",
         "readings", "TRAIL_TIMES_LFZO"),
    (11, "M_y by the paper's (A48) with F_z0, faded near standstill", "moments",
         "rolling_resistance"),
    (12, "M_x by the TNO equation-manual form (4.E69 plus q_sx12–14)", "moments",
         "overturning"),
    (13, "ω from R_e by iteration; φ_t times cos α, reduced and signed like κ",
         "radius", "effective_rolling_radius"),
    (14, "6.1 deflection from the quadratic (A3.3); 6.2 R_l from the equation manual's "
         "F_z(R_l)", "radius", "loaded_radius_62"),
    (15, "mirroring (negative USE_MODE) negates α, γ and φ_t", "evaluate",
         "_evaluate_arrays"),
    (16, "ζ7 (4.100): the arccos argument guarded and clamped (ζ7 = 1 at φ_t = 0)",
         "turn_slip", "ZETA7_GUARD"),
    (17, "M_zφ∞ (4.95) kept ≥ 1e-6", "turn_slip", "MZP_INF_MIN"),
    (18, "S_Hyφ (4.80) = 0 where D_Hyφ = 0 (V_cx = 0)", "turn_slip",
         "SHYP_AT_STANDSTILL"),
    (19, "with turn slip, the F_y0(γ = 0) of combined M_z (4.E74) keeps ζ2, ζ3, ζ4",
         "evaluate", "_evaluate_arrays"),
)


def any_true(mask) -> bool:
    """np.any without its Python-level dispatch (every GUI redraw asks a dozen of these)."""
    return bool(mask.any()) if isinstance(mask, np.ndarray) else bool(mask)


def is_number(x) -> bool:
    """``np.ndim(x) == 0`` without its cost for a Python float (np.ndim looks for an
    ``ndim`` attribute first; a float's AttributeError costs microseconds a call, and a
    GUI redraw asks some seventy of these)."""
    if isinstance(x, np.ndarray):
        return x.ndim == 0
    return isinstance(x, (float, int)) or np.ndim(x) == 0


def times(x, *factors):
    """x·f1·f2·… with the factors that are one number multiplied together first, and not
    at all when that product is 1 (the scaling factors λ and, without turn slip, the ζ are
    mostly 1): at most one full-array multiply for them. Equal to the product written out
    to a few ulp (the order of the scalar products differs)."""
    k = 1.0
    for f in factors:
        if is_number(f):
            k *= float(f)
        else:
            x = x * f
    return x if k == 1.0 else x * k


def sign0(x) -> Array:
    """MATLAB's sign: −1, 0, +1 (reading 1: sgn(0) = 0 where not guarded)."""
    return np.sign(x)


def signed_eps(x) -> Array:
    """EPS with the sign of x, +EPS at 0 (reading 1); x + 0.0 turns −0.0 into +0.0."""
    return np.copysign(EPS, x + 0.0)


def sign1(x) -> Array:
    """sgn with sgn(0) = +1 (E_y (4.E24))."""
    return np.copysign(1.0, x + 0.0)


def low_speed_factors(Vx, vxlow: float) -> tuple[Array | float, Array | float]:
    """(linear, smooth) reduction factors of reading 6; (1, 1) above VXLOW."""
    speed = np.abs(Vx)
    low = speed <= vxlow
    if not any_true(low):
        return 1.0, 1.0
    linear = np.where(low, speed / vxlow, 1.0)
    smooth = np.where(low, 0.5 - 0.5 * np.cos(np.pi * Vx / vxlow), 1.0)  # 1 − W_Vlow
    return linear, smooth


def rolling_low_speed(My, kappa, Vx, vxlow: float) -> Array:
    """Reading 11: M_y faded near standstill, flipped for κ below the low limit, 0 at V = 0."""
    speed = np.abs(Vx)
    # Nothing to do where no point stands still and every κ lies above both the highest
    # upper limit h = VXLOW/|V_cx| − 1 and the highest lower limit −1 − VXLOW − h: a few
    # reductions instead of the masks below.
    lowest, highest = float(np.min(speed)), float(np.max(speed))
    k_min = float(np.min(kappa))
    if lowest > 0.0 and k_min > vxlow / lowest - 1.0 and k_min >= -vxlow - vxlow / highest:
        return My
    with np.errstate(divide="ignore", invalid="ignore"):
        high = vxlow / speed - 1.0
        low = -1.0 - vxlow - high
        inside = (kappa >= low) & (kappa <= high)
        below = kappa < low
        if any_true(inside):
            fade = np.sin(0.5 * np.pi * (kappa + 1.0) / (high + 1.0))
            My = np.where(inside, My * fade, My)
        if any_true(below):
            My = np.where(below, -My, My)
    return np.where(speed == 0.0, 0.0, My) if any_true(speed == 0.0) else My
