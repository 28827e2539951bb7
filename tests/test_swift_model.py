"""The inline right-hand side agrees with the documented equation functions."""

from __future__ import annotations

import math

import numpy as np
import pytest

from models import load_tyre, rdf
from models.swift.contact import effective_rolling_radius
from models.swift.model import INDEX, OUTPUTS, STATES, Rig
from models.swift.parameters import SwiftParameters
from models.swift.ring import belt_stiffness
from models.swift.road import EffectiveRoad
from models.swift.simulate import make_model
from models.swift.vertical import free_radius, load_factor, residual_vertical_force
from tests.conftest import MANUAL_TYRE


def test_rhs_matches_the_equation_functions():
    tyre = load_tyre(MANUAL_TYRE)
    p = SwiftParameters.from_params(tyre)
    road = rdf.cleat(0.01, 0.05, start=1.0)
    rig = Rig(speed=12.0, x0=0.9, height=0.3, slip_angle=0.02)
    model = make_model(tyre, road, rig, increment=0.01, use_mode=24)
    y = np.zeros(len(STATES))
    values = {"omega": 39.0, "rho_bx": 3e-4, "rho_bz": 3e-3, "rho_btheta": 1e-3,
              "v_bz": 0.05, "rho_rx": 1e-4, "q_x": 0.01, "a": 0.05, "rho_bq": 2.5e-3,
              "rho_by": 1e-4, "rho_ry": 2e-4, "zeta_y": 0.01}
    for name, value in values.items():
        y[INDEX[name]] = value
    model.slip.refresh(4500.0, 0.01, 0.01)
    out = [0.0] * len(OUTPUTS)
    model.rhs(0.01, y.tolist(), out)
    o = dict(zip(OUTPUTS, out, strict=True))
    # the follower sees the exact basic curve (up to the 0.5 mm grid)
    xb = 0.9 + 12.0 * 0.01 + 3e-4
    env = EffectiveRoad(road, tyre, 0.01)
    spacing = 2 * (p.q_limp1 * 0.05 + p.q_limp2 * 0.05**2)
    zr, zf = env.basic_curve(np.array([xb - spacing / 2, xb + spacing / 2]))
    assert o["w"] == pytest.approx((zr + zf) / 2, abs=2e-6)
    assert o["beta"] == pytest.approx(math.atan((zf - zr) / spacing), abs=1e-4)
    # vertical: residual spring of vertical.py at the state's deflection and belt stiffness
    c_bx, _ = belt_stiffness(39.0, 2.5e-3, p)
    Frx = p.c_rx * 1e-4
    Fry = p.c_ry * 2e-4
    s = load_factor(39.0, Frx, Fry, p)
    Fn = residual_vertical_force(o["rho_rz"], s, c_bx, p)
    # VERTICAL_DAMPING on the rate of the belt's approach to the plane: the belt's
    # vertical speed and the effective road rising under it (dw/dx·V)
    cb = math.cos(o["beta"])
    h = 1e-6
    ends = np.array([xb - spacing / 2, xb + spacing / 2])
    dwdx = np.mean((env.basic_curve(ends + h) - env.basic_curve(ends - h)) / (2 * h))
    rate = (0.0 - dwdx * 12.0) * cb + 0.05 * cb
    # the spring part exactly; the damping part to 2 %: the rhs takes dw/dx from the 0.5 mm
    # table of the basic curve (one cell's chord), the test the curve's own derivative
    assert o["Fn"] == pytest.approx(Fn - p.Kz * rate, abs=1e-6 * Fn + 0.02 * abs(p.Kz * rate))
    # effective rolling radius (222) at the total deflection
    rho_z = float(free_radius(39.0, p)) - o["Rl"]
    assert o["Re"] == pytest.approx(float(effective_rolling_radius(free_radius(39.0, p),
                                                                   rho_z, p)))
    # slip forces: the SlipForces expansion at the state's load and slips
    Fx, Fy, Mz, My, _ = model.slip.forces(o["Fn"], o["kappa"], o["alpha"])
    assert (o["Fx_contact"], o["Fy"], o["Mz"], o["My"]) == pytest.approx((Fx, Fy, Mz, My))
    # and the expansion is the Magic Formula near its point (second order: a band of
    # ±3 % load and ±0.002 slip costs well under 0.1 %)
    Fz, kappa, alpha = 4000.0, 0.01, 0.02
    model.slip.refresh(Fz * 1.03, kappa + 0.002, alpha - 0.002)
    near = model.slip.forces(Fz, kappa, alpha)
    exact = model.slip.exact(Fz, kappa, alpha)
    for value, name in zip(near, ("Fx", "Fy", "Mz", "My", "Mx"), strict=True):
        assert value == pytest.approx(float(exact[name]), rel=1e-3, abs=1e-3), name
    model.slip.refresh(Fz, kappa, alpha)  # at the point itself: exact
    assert model.slip.forces(Fz, kappa, alpha)[0] == float(exact["Fx"])


def test_distances_to_an_inclined_effective_plane_are_exact():
    """A frozen state over the plane z = 0.1·x (tan β = 0.1, √(1 + 0.1²) = 1.00498756):
    the follower, under the belt centre x + ρbx = 1.003 m, reads w = 0.1003 m, β = atan 0.1.
    Distances to that plane, (z − 0.1·x)/1.00498756:
    - rim centre (1.000, 0.400): 0.3/1.00498756 = 0.2985112 m (the loaded radius R_l)
    - belt centre (1.003, 0.402): 0.3017/1.00498756 = 0.3002028 m (R_Ω − ρ_rz)
    (Measuring from the rim at the belt's x, (z_axle − w)·cos β, drops ρbx·sin β = 0.3 mm.)
    """
    from models.swift.model import SwiftModel
    from models.swift.road import BasicCurveGrid
    from models.swift.slip import SlipForces

    tyre = load_tyre(MANUAL_TYRE)
    p = SwiftParameters.from_params(tyre)
    dx = 0.001
    grid = BasicCurveGrid(x0=0.0, dx=dx, z=tuple(0.1 * dx * np.arange(3001)))
    rig = Rig(speed=10.0, x0=1.0, height=0.4)
    model = SwiftModel(p, rig, grid, SlipForces(tyre, 1, 0.0, rig.Vx, p.q_amin))
    model.slip.refresh(4000.0, 0.0, 0.0)
    y = np.zeros(len(STATES))
    for name, value in {"omega": 32.0, "rho_bx": 0.003, "rho_bz": 0.002, "a": 0.05,
                        "rho_bq": 3e-3}.items():
        y[INDEX[name]] = value
    out = [0.0] * len(OUTPUTS)
    model.rhs(0.0, y.tolist(), out)
    o = dict(zip(OUTPUTS, out, strict=True))
    assert o["w"] == pytest.approx(0.1003, abs=1e-12)
    assert o["beta"] == pytest.approx(math.atan(0.1), abs=1e-12)
    assert o["Rl"] == pytest.approx(0.2985112, abs=1e-7)
    assert float(free_radius(32.0, p)) - o["rho_rz"] == pytest.approx(0.3002028, abs=1e-7)



def test_inline_contact_length_matches_the_contact_functions():
    """The right-hand side writes (231) with its root blend and the FLT_A lag out inline:
    the same numbers as contact.py, above and below the blend load CONTACT_ROOT_BLEND·FNOMIN."""
    from models.swift.contact import (
        CONTACT_ROOT_BLEND,
        contact_length_rate,
        half_contact_length_scalar,
    )

    tyre = load_tyre(MANUAL_TYRE)
    p = SwiftParameters.from_params(tyre)
    road = rdf.cleat(0.01, 0.05, start=5.0)  # level under the wheel
    loads = []
    for height in (0.29, 0.308):  # ≈ 4.9 kN and ≈ 0.8 kN (blend below 1 kN)
        rig = Rig(speed=10.0, x0=1.0, height=height)
        model = make_model(tyre, road, rig, increment=0.01, use_mode=24)
        y = np.zeros(len(STATES))
        for name, value in {"omega": 32.0, "rho_bz": 1e-3, "a": 0.04, "rho_bq": 1e-3}.items():
            y[INDEX[name]] = value
        model.slip.refresh(3000.0, 0.0, 0.0)
        out = [0.0] * len(OUTPUTS)
        f = model.rhs(0.0, y.tolist(), out)
        Fn = dict(zip(OUTPUTS, out, strict=True))["Fn"]
        loads.append(Fn)
        a_target = half_contact_length_scalar(Fn, p.R0, p.Fz0, p.q_a1, p.q_a2)
        assert f[INDEX["a"]] == contact_length_rate(0.04, a_target, p.flt_a)
    assert min(loads) < CONTACT_ROOT_BLEND * p.Fz0 < max(loads), loads
