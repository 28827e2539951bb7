"""Transient slip through the ring and the contact patch, against (236)–(237)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from models import load_tyre, rdf
from models.swift.contact import relaxation_lengths
from models.swift.integrate import Integrator, step_size
from models.swift.model import INDEX, OUTPUTS
from models.swift.parameters import SwiftParameters
from models.swift.ring import belt_stiffness
from models.swift.simulate import make_model, simulate
from tests.conftest import MANUAL_TYRE

V = 10.0


@pytest.fixture(scope="module")
def tyre():
    return load_tyre(MANUAL_TYRE)


@pytest.fixture(scope="module")
def free_rolling(tyre):
    return simulate(tyre, rdf.flat(), speed=V, duration=0.001)


def run_from(tyre, rig, y0, use_mode, duration):
    model = make_model(tyre, rdf.flat(), rig, use_mode=use_mode, duration=duration)
    h = step_size(V, 1e-3)
    t, states, outputs = Integrator(model, h).run(y0, 0.0, round(duration * 1e3) + 1,
                                                  round(1e-3 / h))
    return V * t, states, {name: outputs[:, i] for i, name in enumerate(OUTPUTS)}


def test_lateral_force_builds_up_over_the_relaxation_length_237(tyre, free_rolling):
    """A slip angle switched on at x = 0: Fy reaches 1 − 1/e of its new value after about
    σα of (237), a − Ky·(1/c_by + 1/c_ry + Re²/c_bγ) (≈ 0.37 m for the example)."""
    p = SwiftParameters.from_params(tyre)
    mf = tyre.evaluate(4000.0, 0.0, 0.0, 0.0, Vx=V, use_mode=4)
    Re = free_rolling["Re"][0]
    _, sigma_alpha = relaxation_lengths(p, 4000.0, float(mf["Kx"]), float(mf["Ky"]), Re)
    rig = replace(free_rolling.rig, slip_angle=0.02)
    x, _, out = run_from(tyre, rig, free_rolling.initial_state, 24, 0.4)
    Fy = out["Fy"]
    reached = (Fy - Fy[0]) / (Fy[-1] - Fy[0])
    x63 = x[np.argmax(reached >= 1.0 - math.exp(-1.0))]
    assert 0.3 < float(sigma_alpha) < 0.45
    assert x63 == pytest.approx(float(sigma_alpha), rel=0.12)
    assert Fy[-1] < -500.0  # α > 0 gives Fy < 0 (ISO)


def test_longitudinal_compliances_add_up_as_in_236(tyre, free_rolling):
    """Driving slip: in the settled state the contact patch has moved by
    Fx·(1/c_bx + R_lb²/c_bθ + 1/c_rx) relative to the rim — the compliances of (236)."""
    p = SwiftParameters.from_params(tyre)
    rig = replace(free_rolling.rig, spin="driven")
    y0 = free_rolling.initial_state.copy()
    y0[INDEX["omega"]] *= 1.01
    _, s, out = run_from(tyre, rig, y0, 21, 0.5)
    end = s[-1]
    Fx = out["Fx_contact"][-1]
    assert out["kappa"][-1] == pytest.approx(0.0095, abs=5e-4)
    lever = out["Rl"][-1] + end[INDEX["rho_bz"]]
    c_bx, c_bt = belt_stiffness(end[INDEX["omega"]], end[INDEX["rho_bq"]], p)
    moved = end[INDEX["rho_bx"]] - lever * end[INDEX["rho_btheta"]] + end[INDEX["rho_rx"]]
    moved0 = (free_rolling.initial_state[INDEX["rho_bx"]]
              - lever * free_rolling.initial_state[INDEX["rho_btheta"]]
              + free_rolling.initial_state[INDEX["rho_rx"]])
    Fx0 = free_rolling["Fx_contact"][0]
    compliance = 1.0 / c_bx + lever**2 / c_bt + 1.0 / p.c_rx
    assert (moved - moved0) == pytest.approx((Fx - Fx0) * compliance, rel=2e-3)
