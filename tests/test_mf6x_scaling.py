"""Each MF-Tyre 6.x scaling factor does what its definition says (Pacejka 2012 Table 4.4,
(4.E7)–(4.E78)): λ = 2 against λ = 1, on the quantity it scales."""

from __future__ import annotations

import pytest

from models import mf6x
from models.mf6x.parameters import SCALING
from tests.mf6x_data import synthetic

POINT = dict(Fz=4500.0, kappa=0.06, alpha=0.07, gamma=0.04, Vx=18.0)


def at(**lambdas: float):
    p = synthetic(**lambdas)
    return mf6x.evaluate(p, POINT["Fz"], POINT["kappa"], POINT["alpha"], POINT["gamma"],
                         POINT["Vx"], p=2.5e5)


BASE = None


def base():
    global BASE
    if BASE is None:
        BASE = at()
    return BASE


# λ → (quantity, factor on it when λ goes 1 → 2)
DIRECT = {
    "LCX": ("Cx", 2.0), "LMUX": ("mux", 2.0), "LKX": ("Kx", 2.0), "LHX": ("SHx", 2.0),
    "LCY": ("Cy", 2.0), "LMUY": ("muy", 2.0), "LKY": ("Ky", 2.0),
    "LKYC": ("Kyg0", 2.0), "LTR": ("Dt", 2.0), "LXAL": ("Bxa", 2.0), "LYKA": ("Byk", 2.0),
    "LVYKA": ("SVyk", 2.0), "LMY": ("My", 2.0), "LMX": ("Mx", 2.0),
}  # fmt: skip


@pytest.mark.parametrize("name", sorted(DIRECT))
def test_direct_scaling(name) -> None:
    quantity, factor = DIRECT[name]
    assert float(at(**{name: 2.0})[quantity]) == pytest.approx(
        factor * float(base()[quantity]), rel=1e-12)


def test_lvx_lmux_scale_the_vertical_shift_of_fx() -> None:
    """(4.E18) S_Vx = F_z·(p_Vx1 + p_Vx2·df_z)·λVx·λ'μx."""
    assert float(at(LVX=2.0).SVx) == pytest.approx(2 * float(base().SVx), rel=1e-12)
    assert float(at(LMUX=2.0).SVx) == pytest.approx(2 * float(base().SVx), rel=1e-12)


def test_lex_ley_scale_the_curvatures_below_their_limit() -> None:
    """(4.E14), (4.E24): E·λE, then E ≤ 1 (limits on)."""
    assert float(at(LEX=0.5).Ex) == pytest.approx(0.5 * float(base().Ex), rel=1e-12)
    assert float(at(LEY=0.5).Ey) == pytest.approx(0.5 * float(base().Ey), rel=1e-12)


def test_lhy_lvy_scale_the_camber_free_shifts() -> None:
    """(4.E27) S_Hy = (p_Hy1 + p_Hy2·df_z)·λHy + (K_yγ0·γ − S_Vyγ)/K'_yα;
    (4.E29) S_Vy = F_z·(p_Vy1 + p_Vy2·df_z)·λVy·λ'μy + S_Vyγ."""
    b, h, v = base(), at(LHY=2.0), at(LVY=2.0)
    camber_h = float(b.SHy) - float(at(LHY=0.0).SHy)
    assert float(h.SHy) == pytest.approx(float(b.SHy) + camber_h, rel=1e-12)
    camber_v = float(at(LVY=0.0).SVy)
    assert float(v.SVy) == pytest.approx(2 * float(b.SVy) - camber_v, rel=1e-12)
    assert camber_v == pytest.approx(float(b.SVyg), rel=1e-12)


def test_lres_lkzc_scale_the_two_parts_of_dr() -> None:
    """(4.E47) D_r = F_z·R0·{(q_Dz6 + q_Dz7·df_z)·λr + (…)·γ·λKzγ}·λ*μy·sgn(V)·cos α."""
    b = float(base().Dr)
    residual = float(at(LKZC=0.0).Dr)
    camber = float(at(LRES=0.0).Dr)
    assert residual + camber == pytest.approx(b, rel=1e-12)
    assert float(at(LRES=2.0).Dr) == pytest.approx(2 * residual + camber, rel=1e-12)
    assert float(at(LKZC=2.0).Dr) == pytest.approx(residual + 2 * camber, rel=1e-12)


def test_lvmx_scales_the_vertical_shift_of_mx() -> None:
    """(4.E69) q_sx1·λVMx inside λMx·R0·F_z·{…}."""
    p = synthetic()
    shift = p.UNLOADED_RADIUS * POINT["Fz"] * p.QSX1
    assert float(at(LVMX=2.0).Mx) == pytest.approx(float(base().Mx) + shift, rel=1e-12)


def test_ls_scales_the_moment_arm() -> None:
    assert float(at(LS=2.0).s) == pytest.approx(2 * float(base().s), rel=1e-12)  # (A56)


def test_lfzo_scales_the_nominal_load_and_the_trail() -> None:
    """(4.E1) F'_z0 = F_z0·λFz0 in df_z; t of combined slip × λFz0 (reading 10)."""
    r = at(LFZO=2.0)
    p = synthetic()
    assert float(r.dfz) == pytest.approx((POINT["Fz"] - 2 * p.FNOMIN) / (2 * p.FNOMIN))
    import math

    x, Bt, Ct, Et = (float(r[k]) for k in ("alpha_t_eq", "Bt", "Ct", "Et"))
    shape = math.cos(Ct * math.atan(Bt * x - Et * (Bt * x - math.atan(Bt * x))))
    untimed = float(r.Dt) * shape * float(r.cos_alpha_prime)
    assert float(r.t) == pytest.approx(2.0 * untimed, rel=1e-12)


def test_lmuv_decays_friction_with_slip_speed() -> None:
    """(4.E7) λ*μ = λμ/(1 + λμV·V_s/V0), V_s = |V_x|·√(κ² + tan²α); default 0: no decay."""
    import math

    p = synthetic()
    assert p.LMUV == 0.0
    r = at(LMUV=0.5)
    Vs = POINT["Vx"] * math.hypot(POINT["kappa"], math.tan(POINT["alpha"]))
    factor = 1.0 / (1.0 + 0.5 * Vs / p.LONGVL)
    assert float(r.mux) == pytest.approx(factor * float(base().mux), rel=1e-12)
    assert float(r.muy) == pytest.approx(factor * float(base().muy), rel=1e-12)


def test_lmp_scales_the_turn_slip_moment() -> None:
    """(4.95) M_zφ∞ = q_Crφ1·|μy|·R0·F_z·√(F_z/F'_z0)·λMφ: with turn slip on, λMφ changes
    M_z; with it off nothing."""
    p1, p2 = synthetic(), synthetic(LMP=2.0)
    args = (4000.0, 0.0, 0.02, 0.0, 10.0)
    on1 = mf6x.evaluate(p1, *args, turn_slip=True, phit=0.2)
    on2 = mf6x.evaluate(p2, *args, turn_slip=True, phit=0.2)
    assert float(on2.Mz) != pytest.approx(float(on1.Mz), rel=1e-4)
    assert float(mf6x.evaluate(p2, *args).Mz) == float(mf6x.evaluate(p1, *args).Mz)


def test_every_6x_scaling_factor_is_tested() -> None:
    tested = set(DIRECT) | {"LVX", "LEX", "LEY", "LHY", "LVY", "LRES", "LKZC", "LVMX", "LS",
                            "LFZO", "LMUV", "LMP"}
    assert set(SCALING) == tested


def test_schema_tables_are_the_6x_model() -> None:
    """The schema offers for MF-Tyre 6.x exactly the λ the 6.x equations read, each with a
    group, and every key models.mf6x reads is a 6.x key of the schema."""
    from models import schema
    from models.mf6x.parameters import KEYS

    kind = schema.ModelKind.MF6X
    factors = schema.scaling_factors(kind)
    assert {s.key for s in factors} == set(SCALING)
    assert {s.key: s.group for s in factors}["LMP"] == "turn slip"
    assert {s.key: s.default for s in factors}["LMUV"] == 0.0
    assert {s.key: s.default for s in factors} == {k: 0.0 if k == "LMUV" else 1.0
                                                   for k in SCALING}
    sixx = {spec.key for spec in schema.parameters_for(kind).values()}
    assert set(KEYS) - sixx == set()
    pky4 = schema.find("PKY4", "LATERAL_COEFFICIENTS").for_model(kind)
    assert pky4.default == 2.0 and "4.E25" in pky4.explanation
