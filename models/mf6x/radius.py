"""MF-Tyre 6.x radii: free-spinning and effective rolling radius (paper (1), (5), (7)),
the deflection and loaded radius of 6.1 (book (A3.3)) and 6.2 (equation manual, with
camber), and the contact patch (paper (9), (10)).

Readings 13 and 14 of models.mf6x.readings. The 6.2 loaded radius is the root R_l of
F_z(R_l) = F_z, solved by a bracketed regula falsi (Illinois) that never leaves its
bracket: any load, F_z → 0 included, gives a finite R_l ≤ R_Ω.
"""

from __future__ import annotations

import numpy as np

from models.mf6x.parameters import MF6Parameters

Array = np.ndarray

RE_TOLERANCE = 1e-9   # m, convergence of the R_e ↔ ω iteration (reading 13)
RE_ITERATIONS = 50
RL_TOLERANCE = 1e-6   # × F_z0, convergence of the 6.2 loaded radius
RL_ITERATIONS = 60


def vertical_stiffness(p: MF6Parameters, dpi) -> Array:
    """(5) C_z = C_z0·(1 + p_Fz1·dp_i)."""
    return p.VERTICAL_STIFFNESS * (1.0 + p.PFZ1 * dpi)


def free_radius(p: MF6Parameters, omega) -> Array:
    """(1) R_Ω = R0·(q_re0 + q_V1·(Ω·R0/V0)²)."""
    w = omega * p.R0 / p.LONGVL
    return p.R0 * (p.Q_RE0 + p.Q_V1 * w * w)


def effective_rolling_radius(p: MF6Parameters, Fz_raw, kappa_raw, Vx, dpi
                             ) -> tuple[Array, Array, Array]:
    """(7) R_e = R_Ω − (F_z0/C_z)·(D·arctan(B·F_z/F_z0) + F·F_z/F_z0), with ω = (1 + κ)·V_x/R_e
    (book (2.5)) iterated to RE_TOLERANCE (reading 13). Returns (R_e, R_Ω, ω)."""
    fz = Fz_raw / p.Fz0
    sink = (p.Fz0 / vertical_stiffness(p, dpi)) * (p.DREFF * np.arctan(p.BREFF * fz)
                                                   + p.FREFF * fz)
    # start from R_e without the speed growth (q_V1 = 0): one or two steps then converge
    Re = np.broadcast_to(p.R0 * p.Q_RE0 - sink, np.broadcast(fz, kappa_raw, Vx, dpi).shape)
    spin_speed = (1.0 + kappa_raw) * Vx
    for _ in range(RE_ITERATIONS):
        omega = spin_speed / Re
        Romega = free_radius(p, omega)
        new = Romega - sink
        done = np.max(np.abs(new - Re), initial=0.0) <= RE_TOLERANCE
        Re = new
        if done:
            break
    omega = spin_speed / Re
    return Re, free_radius(p, omega), omega


def load_61(p: MF6Parameters, rho, Fx, Fy, omega, dpi) -> Array:
    """(A3.3) the vertical force of MF-Tyre 6.1 from the deflection ρ with speed, pressure
    and the horizontal forces: F_z = (q_Fz1·ρ/R0 + q_Fz2·(ρ/R0)²)·(1 + q_V2·R0|Ω|/V0
    − (q_Fcx·F_x/F_z0)² − (q_Fcy·F_y/F_z0)²)·(1 + p_Fz1·dp_i)·F_z0 (0 for ρ ≤ 0)."""
    x = np.maximum(rho, 0.0) / p.R0
    fx, fy = p.Q_FCX * Fx / p.Fz0, p.Q_FCY * Fy / p.Fz0
    effects = (1.0 + p.Q_V2 * (p.R0 / p.LONGVL) * np.abs(omega) - fx * fx - fy * fy) \
        * (1.0 + p.PFZ1 * dpi)
    return (p.Q_FZ1 * x + p.Q_FZ2 * x * x) * effects * p.Fz0


def deflection_61(p: MF6Parameters, Fz, Fx, Fy, omega, dpi) -> Array:
    """(A3.3) F_z = (q_Fz1·ρ/R0 + q_Fz2·(ρ/R0)²)·(1 + q_V2·R0|Ω|/V0 − (q_Fcx·F_x/F_z0)²
    − (q_Fcy·F_y/F_z0)²)·(1 + p_Fz1·dp_i)·F_z0, solved for ρ ≥ 0 (reading 14)."""
    fx, fy = p.Q_FCX * Fx / p.Fz0, p.Q_FCY * Fy / p.Fz0
    effects = (1.0 + p.Q_V2 * (p.R0 / p.LONGVL) * np.abs(omega) - fx * fx - fy * fy) \
        * (1.0 + p.PFZ1 * dpi) * p.Fz0
    c = Fz / effects                                              # q2·x² + q1·x − c = 0
    disc = np.maximum(p.Q_FZ1 * p.Q_FZ1 + 4.0 * p.Q_FZ2 * c, 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        x = 2.0 * c / (p.Q_FZ1 + np.sqrt(disc))                   # = (−q1 + √disc)/(2·q2)
    return np.maximum(np.nan_to_num(x, nan=0.0, posinf=0.0, neginf=0.0) * p.R0, 0.0)


def load_62(p: MF6Parameters, Rl, gamma, Fx, Fy, omega, Romega, dpi) -> tuple[Array, Array]:
    """F_z(R_l) of MF-Tyre 6.2 (equation manual): camber deflection with q_cam1–3, the
    asymmetric F_y offset with q_Fys1–3, F_y influence with ρ^q_Fcy2. Returns (F_z, ρ_z)."""
    ratio = Rl / Romega
    Sfyg = (p.Q_FYS1 + p.Q_FYS2 * ratio + p.Q_FYS3 * ratio * ratio) * gamma
    rho_fr = np.maximum(Romega - Rl, 0.0)
    rtw = (1.075 - 0.5 * p.ASPECT_RATIO) * p.WIDTH                   # reference tread width
    num = (p.Q_CAM1 * Rl + p.Q_CAM2 * Rl * Rl) * gamma
    den = (p.Q_CAM1 * Romega + p.Q_CAM2 * Romega * Romega) * gamma
    with np.errstate(divide="ignore", invalid="ignore"):
        rho_g = (num * num) * (rtw / 8.0) * np.abs(np.tan(gamma)) / (den * den) \
            - p.Q_CAM3 * rho_fr * np.abs(gamma)
    rho_g = np.where(np.isnan(rho_g), 0.0, rho_g)                    # γ = 0: 0/0 → 0
    rho = np.maximum(rho_fr + rho_g, 1e-12)
    with np.errstate(divide="ignore", invalid="ignore"):
        fy_term = (rho / p.R0) ** p.Q_FCY2 * (p.Q_FCY * (Fy - Sfyg) / p.Fz0)
    fx_term = p.Q_FCX * Fx / p.Fz0
    corr = (1.0 + p.Q_V2 * (p.R0 / p.LONGVL) * np.abs(omega) - fx_term * fx_term
            - fy_term * fy_term) * (1.0 + p.PFZ1 * dpi)
    x = rho / p.R0
    return corr * (p.Q_FZ1 * x + p.Q_FZ2 * x * x) * p.Fz0, rho


def loaded_radius_62(p: MF6Parameters, Fz_target, gamma, Fx, Fy, omega, Romega, dpi
                     ) -> tuple[Array, Array]:
    """R_l with F_z(R_l) = F_z (6.2), bracketed in [R_lo, R_Ω]; returns (R_l, ρ_z).

    F_z(R_l) falls as R_l grows towards R_Ω. The upper end R_Ω (no belt deflection) holds
    the root unless camber alone already carries more than F_z there (then R_l = R_Ω, the
    least load this model can give); the lower end is lowered until it carries F_z.
    """
    shape = np.broadcast(Fz_target, gamma, Fx, Fy, omega, Romega, dpi).shape
    target = np.broadcast_to(Fz_target, shape)
    hi = np.array(np.broadcast_to(Romega, shape), dtype=float)

    def f(r):
        return load_62(p, r, gamma, Fx, Fy, omega, Romega, dpi)[0] - target

    f_hi = np.broadcast_to(f(hi), shape).copy()
    step = np.maximum(2.0 * target / p.VERTICAL_STIFFNESS, 1e-4 * p.R0)
    lo = hi - step
    f_lo = np.broadcast_to(f(lo), shape).copy()
    for _ in range(40):  # widen downwards until the lower end carries at least F_z
        short = f_lo < 0.0
        if not np.any(short):
            break
        step = np.where(short, 2.0 * step, step)
        lo = np.where(short, np.maximum(hi - step, 1e-3 * p.R0), lo)
        f_lo = np.where(short, f(lo), f_lo)
    tol = RL_TOLERANCE * p.Fz0
    above = f_hi >= 0.0   # camber alone carries ≥ F_z at R_Ω: R_l = R_Ω
    r = np.where(above, hi, lo)
    side = np.zeros(shape)
    for _ in range(RL_ITERATIONS):
        r = np.where(above, hi, (lo * f_hi - hi * f_lo) / (f_hi - f_lo + (f_hi == f_lo)))
        r = np.minimum(np.maximum(r, lo), hi)  # stays in [R_lo, R_Ω] even without a root
        fr = f(r)
        if np.all(above | (np.abs(fr) <= tol)):
            break
        pos = fr > 0.0
        lo, f_lo = np.where(pos, r, lo), np.where(pos, fr, f_lo)
        hi, f_hi = np.where(pos, hi, r), np.where(pos, f_hi, fr)
        # Illinois: halve the function value of the end that stayed twice
        f_hi = np.where(pos & (side > 0), 0.5 * f_hi, f_hi)
        f_lo = np.where(~pos & (side < 0), 0.5 * f_lo, f_lo)
        side = np.where(pos, 1.0, -1.0)
    rho = load_62(p, r, gamma, Fx, Fy, omega, Romega, dpi)[1]
    return r, rho


def contact_patch(p: MF6Parameters, Fz_raw, dpi) -> tuple[Array, Array]:
    """Half length a (9) and half width b (10) of the contact patch:
    a = R0·(q_ra2·F_z/(C_z·R0) + q_ra1·√(F_z/(C_z·R0))),
    b = W·(q_rb2·F_z/(C_z·R0) + q_rb1·(F_z/(C_z·R0))^⅓),
    with F_z limited where the tyre bottoms (R0 − F_z/C_z < RIM_RADIUS + BOTTOM_OFFST)."""
    Cz = vertical_stiffness(p, dpi)
    Fz = np.minimum(Fz_raw, np.maximum((p.R0 - p.RIM_RADIUS - p.BOTTOM_OFFST) * Cz, 0.0)) \
        if p.RIM_RADIUS > 0.0 else Fz_raw
    x = Fz / (Cz * p.R0)
    a = p.R0 * (p.Q_RA2 * x + p.Q_RA1 * np.sqrt(x))
    b = p.WIDTH * (p.Q_RB2 * x + p.Q_RB1 * np.cbrt(x))
    return a, b
