"""Vertical force (217)–(221), bottoming, contact length (231) and relaxation (236)–(237).

Hand values for the manual's example (Cz = 196261 N/m, R0 = 0.3135 m, Fz0 = 4000 N,
Q_FZ2 = 14.3468):
- (221): Cz·R0/Fz0 = 15.38196, q_Fz1 = √(15.38196² − 4·14.3468) = √179.2186 = 13.38726
- (220) at Fz0 (Ω = 0): q2·ρ̄² + q1·ρ̄ = 1 → ρ̄ = (−q1 + √(q1² + 4·q2))/(2·q2)
  = (−13.38726 + 15.38196)/28.6936 = 0.069517 → ρ = 21.794 mm
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from models import load_tyre, rdf
from models.swift.contact import (
    adhesion_level,
    effective_rolling_radius,
    half_contact_length,
    relaxation_lengths,
)
from models.swift.parameters import SwiftParameters, vertical_q_fz1
from models.swift.ring import belt_stiffness
from models.swift.simulate import simulate
from models.swift.vertical import (
    MAX_SERIES_STIFFNESS_RATIO,
    free_radius,
    load_factor,
    overall_deflection,
    overall_vertical_force,
    residual_vertical_force,
    with_bottoming,
)
from tests.conftest import MANUAL_TYRE


@pytest.fixture(scope="module")
def tyre():
    return load_tyre(MANUAL_TYRE)


@pytest.fixture(scope="module")
def p(tyre):
    return SwiftParameters.from_params(tyre)


def test_q_fz1_from_221(p):
    assert p.q_fz1 == pytest.approx(13.38726, abs=1e-4)
    assert vertical_q_fz1(196261.0, 0.3135, 4000.0, 14.3468) == pytest.approx(13.38726, abs=1e-4)
    with pytest.raises(ValueError):
        vertical_q_fz1(1000.0, 0.3135, 4000.0, 14.3468)


def test_overall_characteristic_220(p):
    assert overall_deflection(4000.0, 1.0, p) == pytest.approx(0.021794, abs=2e-6)
    assert overall_vertical_force(0.021794, 1.0, p) == pytest.approx(4000.0, rel=1e-4)
    h = 1e-7  # its slope at Fz0 is VERTICAL_STIFFNESS (221)
    rho = overall_deflection(4000.0, 1.0, p)
    slope = (overall_vertical_force(rho + h, 1.0, p) - overall_vertical_force(rho - h, 1.0, p))
    assert slope / (2 * h) == pytest.approx(196261.0, rel=1e-6)
    assert overall_vertical_force(-0.001, 1.0, p) == 0.0
    # the bracket of (220) scales the force: 1 + (Q_V2/Ω0)·|Ω̄| at zero slip forces for this
    # SWIFT-Tyre 1.0 file (the ruling): Ω0 = 16.667/0.3135 = 53.16427 rad/s
    assert load_factor(p.Omega0, 0.0, 0.0, p) == pytest.approx(1.0 + 2.4892 / 53.16427)


def test_series_pair_reproduces_220(p):
    c_bz = p.c_bx0
    for s in (1.0, 1.7):
        for F in (200.0, 2000.0, 4000.0, 8000.0):
            total = overall_deflection(F, s, p)
            residual = total - F / c_bz  # the belt spring takes F/c_bz of the deflection
            assert residual_vertical_force(residual, s, c_bz, p) == pytest.approx(F, rel=1e-9)
    assert residual_vertical_force(-1e-3, 1.0, c_bz, p) == 0.0


def test_series_pair_stays_finite_where_220_is_too_stiff(p):
    soft_belt = 0.3 * p.c_bx0  # softer than (220) at s = 4: no exact series solution
    rho = np.linspace(1e-4, 0.04, 400)
    F = np.array([residual_vertical_force(r, 4.0, soft_belt, p) for r in rho])
    assert np.all(np.isfinite(F)) and np.all(np.diff(F) > 0.0)
    # without the cap the quadratic folds (B ≥ 0) and the force runs away; with it the
    # residual spring stays within two decades of the belt
    k = np.diff(F) / np.diff(rho)
    assert k.max() < 100.0 * soft_belt
    assert MAX_SERIES_STIFFNESS_RATIO < 1.0


def test_bottoming_blend(p):
    R_free = p.rim_radius + p.bottom_offst + 0.05
    assert with_bottoming(3000.0, R_free, p) == 3000.0  # far from the rim: normal curve
    R_deep = p.rim_radius + p.bottom_offst - 0.01  # 10 mm into the bottoming spring: 20 kN
    assert with_bottoming(3000.0, R_deep, p) == pytest.approx(p.bottom_stiff * 0.01)
    # C¹ across the band: values and slopes continuous at its edges
    R = np.linspace(R_deep, R_free, 20001)
    F = np.array([with_bottoming(5000.0, r, p) for r in R])
    assert np.all(np.diff(F) <= 1e-9)  # more deflection, more force
    slope = np.diff(F) / np.diff(R)
    assert np.max(np.abs(np.diff(slope))) < 0.01 * p.bottom_stiff
    assert np.all(F >= 5000.0 - 1e-9)  # never below either curve
    spring = p.bottom_stiff * (p.rim_radius + p.bottom_offst - R)
    assert np.all(F - spring >= -1e-9)


def test_static_vertical_stiffness_of_the_rig_is_cz(tyre):
    """Standing on a flat road (Ω = 0): dFz/d(axle height) at FNOMIN equals (221)'s Cz."""
    base = simulate(tyre, rdf.flat(), speed=0.0, duration=0.002, spin="driven", omega=0.0)
    h = base.rig.height
    assert base["Fz"][0] == pytest.approx(4000.0, rel=1e-9)
    loads = [simulate(tyre, rdf.flat(), speed=0.0, duration=0.002, spin="driven", omega=0.0,
                      height=h + dh)["Fz"][0] for dh in (-1e-4, 1e-4)]
    assert (loads[0] - loads[1]) / 2e-4 == pytest.approx(196261.0, rel=1e-3)


def test_free_radius_and_belt_stiffness_with_speed(p):
    assert free_radius(0.0, p) == pytest.approx(0.997448166 * 0.3135)
    assert free_radius(p.Omega0, p) == pytest.approx((0.997448166 + 7.15073791e-5) * 0.3135)
    # the same one formula on arrays (the 3-D view, the CSV) as on floats (the rig)
    np.testing.assert_allclose(free_radius(np.array([0.0, p.Omega0]), p),
                               [0.997448166 * 0.3135, (0.997448166 + 7.15073791e-5) * 0.3135])
    # (209)–(210): no correction at standstill, 1 − q·√(Ω̄·ρ/R0) when rolling
    assert belt_stiffness(0.0, 0.003, p) == pytest.approx((p.c_bx0, p.c_bt0))
    c_bx, _ = belt_stiffness(p.Omega0, 0.3135 * 0.01, p)  # Ω̄ = 1, ρ̄ = 0.01
    assert c_bx == pytest.approx(p.c_bx0 * (1 - 3.9567458 * 0.1))


def test_contact_length_and_rolling_radius(p):
    a = half_contact_length(np.array([0.0, 1000.0, 4000.0]), p.R0, p.Fz0, p.q_a1, p.q_a2)
    # (231) normalised: a = R0·(q_a2·Fz/Fz0 + q_a1·√(Fz/Fz0))
    assert a[0] == 0.0
    assert a[1] == pytest.approx(0.3135 * (0.0353429027 * 0.25 + 0.135228475 * 0.5))
    assert a[2] == pytest.approx(0.053474, abs=1e-6)
    # (222): at the nominal deflection ρd = 1: Re = R_Ω − ρFz0·(D·atan(B) + F)
    rho_fz0 = 4000.0 / 196261.0
    expected = 0.31 - rho_fz0 * (0.23 * math.atan(9.0) + 0.01)
    assert float(effective_rolling_radius(0.31, rho_fz0, p)) == pytest.approx(expected)


def test_contact_length_root_is_blended_near_zero_load(p):
    from models.swift.contact import CONTACT_ROOT_BLEND

    Fr = CONTACT_ROOT_BLEND * p.Fz0  # above: (231) as printed
    F = np.array([Fr * (1 - 1e-7), Fr, Fr * (1 + 1e-7), 2 * Fr])
    a = half_contact_length(F, p.R0, p.Fz0, p.q_a1, p.q_a2)
    exact = p.R0 * (p.q_a2 * F / p.Fz0 + p.q_a1 * np.sqrt(F / p.Fz0))
    np.testing.assert_allclose(a[1:], exact[1:], rtol=1e-12)
    assert a[0] == pytest.approx(exact[0], rel=1e-9)  # continuous, and C¹:
    slope_in = (a[1] - a[0]) / (F[1] - F[0])
    slope_out = (a[2] - a[1]) / (F[2] - F[1])
    assert slope_in == pytest.approx(slope_out, rel=1e-4)
    small = half_contact_length(np.array([0.0, 1.0]), p.R0, p.Fz0, p.q_a1, p.q_a2)
    assert small[1] / 1.0 < 1e-4  # finite slope at zero load (√ would give 2.1 mm at 1 N)


def test_relaxation_lengths_236_237(p):
    Kx, Ky, Re = 80000.0, -60000.0, 0.305
    s_k, s_a = relaxation_lengths(p, 4000.0, Kx, Ky, Re)
    a = 0.053474
    assert float(s_k) == pytest.approx(
        a + Kx * (1 / p.c_bx0 + 1 / p.c_rx + Re**2 / p.c_bt0), rel=1e-5)
    assert float(s_a) == pytest.approx(
        a + 60000.0 * (1 / p.c_by + 1 / p.c_ry + Re**2 / p.c_bg), rel=1e-5)
    assert float(s_a) > a and float(s_k) > a  # compliances lengthen the relaxation


def test_adhesion_level(p):
    # (232)–(233): 1 − s for s beyond the band, smooth and below 1 inside it
    assert adhesion_level(0.5, 0.0, 1.0, 1.0, 0.3) == pytest.approx(0.5)
    assert adhesion_level(0.0, 0.0, 1.0, 1.0, 0.3) == pytest.approx(1.0 - 0.15)
    inside = [adhesion_level(k, 0.0, 1.0, 1.0, 0.3) for k in np.linspace(0.29, 0.31, 5)]
    assert np.all(np.abs(np.diff(inside)) < 0.0051)
    assert adhesion_level(5.0, 5.0, 1.0, 1.0, 0.3) > 0.0  # floored at full sliding
