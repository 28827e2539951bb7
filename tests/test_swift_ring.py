"""The rigid ring with the rim held fixed: modes from the model's own linearisation, energy.

The frequencies implied by the manual's example file (205/60 R15), worked out by hand from
(200)–(206) and the note's readings (docs/readings.md, "Checks"):
  Ct0 = 4000/0.3135 = 12759.2 N/m,  Cr0 = 4000·0.3135 = 1254 N·m,  I0 = 9.3·0.3135² = 0.91403
  c_bx = 121.3872·Ct0 = 1.54880e6 N/m,  m_b = 0.76344086·9.3 = 7.1000 kg  → √(c/m)/2π = 74.33 Hz
  c_bθ = 61.9617225·Cr0 = 77700 N·m,   I_by = 0.695823475·I0 = 0.63600   → 55.63 Hz
  c_by = 40.049625·Ct0 = 5.1100e5 N/m                                    → 42.70 Hz
  c_bγ = 20.3349282·Cr0 = 25500 N·m,   I_bx = 0.356664234·I0 = 0.32600   → 44.51 Hz
Damping ratios are the file's K_BX, K_BT, K_BY, K_BGAM (k = 2κ√(mc), note "Damping").
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from models import load_tyre, rdf
from models.swift.integrate import Integrator, numerical_jacobian
from models.swift.model import INDEX, STATES, Rig
from models.swift.parameters import SwiftParameters
from models.swift.simulate import make_model
from tests.conftest import MANUAL_TYRE

BELT = ("rho_bx", "rho_bz", "rho_btheta", "v_bx", "v_bz", "v_btheta",
        "rho_by", "rho_bgamma", "rho_bpsi", "v_by", "v_bgamma", "v_bpsi")
EXPECTED_HZ = {"translation": 74.33, "wind-up": 55.63, "lateral": 42.70, "camber/yaw": 44.51}
LIFTED = Rig(speed=0.0, height=1.0, spin="driven")  # axle 1 m up: no road contact


@pytest.fixture(scope="module")
def tyre():
    return load_tyre(MANUAL_TYRE)


def belt_modes(model, y=None, states=BELT):
    """Eigenvalues of the model's Jacobian restricted to the belt (rim and patch held)."""
    y = np.zeros(len(STATES)) if y is None else y
    model.slip.refresh(0.0, 0.0, 0.0)
    held = [i for i, name in enumerate(STATES) if name not in states]
    A = numerical_jacobian(model.rhs, 0.0, y, frozen=held, central=True)
    keep = [INDEX[name] for name in states]
    ev = np.linalg.eigvals(A[np.ix_(keep, keep)])
    return ev[ev.imag > 1.0]


def test_file_parameters_give_the_hand_computed_frequencies(tyre):
    p = SwiftParameters.from_params(tyre)
    assert p.c_bx0 == pytest.approx(1.54880e6, rel=1e-4)
    assert p.m_b == pytest.approx(7.1000, rel=1e-4)
    assert p.I_by == pytest.approx(0.63600, rel=1e-4)
    assert p.I_bx == pytest.approx(0.32600, rel=1e-4)
    f = p.belt_frequencies()
    assert f["in-plane translation"] == pytest.approx(74.33, abs=0.01)
    assert f["wind-up"] == pytest.approx(55.63, abs=0.01)


def test_linearised_belt_modes_match_the_file(tyre):
    model = make_model(tyre, rdf.flat(), LIFTED, use_mode=24)
    ev = belt_modes(model)
    natural = np.abs(ev) / (2 * math.pi)  # |λ| = ω_n of a damped oscillator
    ratio = -ev.real / np.abs(ev)
    found = sorted(zip(natural, ratio, strict=True))
    # translation x and z are one frequency (c_bz = c_bx, (212)); camber and yaw too (216)
    expected = sorted([(74.33, 0.113761382), (74.33, 0.113761382), (55.63, 0.0398641872),
                       (42.70, 0.141974205), (44.51, 0.0185199476), (44.51, 0.0185199476)])
    assert len(found) == len(expected)
    for (f, zeta), (f_exp, zeta_exp) in zip(found, expected, strict=True):
        assert f == pytest.approx(f_exp, abs=0.02)
        assert zeta == pytest.approx(zeta_exp, rel=1e-3)


def test_gyroscopic_coupling_splits_camber_and_yaw(tyre):
    """Spinning belt: I_bx·ω² ∓ I_by·Ω·ω − c_bγ = 0, so ω₊ − ω₋ = I_by·Ω/I_bx, ω₊·ω₋ = c_bγ/I_bx."""
    p = SwiftParameters.from_params(tyre).undamped()
    Omega = 80.0
    model = make_model(tyre, rdf.flat(), LIFTED, params=p, use_mode=24)
    y = np.zeros(len(STATES))
    y[INDEX["omega"]] = Omega
    tilt = ("rho_bgamma", "rho_bpsi", "v_bgamma", "v_bpsi")
    low, high = np.sort(np.abs(belt_modes(model, y, tilt).imag))
    assert high - low == pytest.approx(p.I_by * Omega / p.I_bx, rel=1e-4)
    assert high * low == pytest.approx(p.c_bg / p.I_bx, rel=1e-4)


def test_undamped_free_vibration_conserves_energy(tyre):
    p = SwiftParameters.from_params(tyre).undamped()
    model = make_model(tyre, rdf.flat(), LIFTED, params=p, use_mode=24)
    y0 = np.zeros(len(STATES))
    for name, value in {"rho_bx": 1e-3, "rho_bz": -5e-4, "rho_btheta": 2e-3, "rho_by": 1e-3,
                        "rho_bgamma": 2e-3, "rho_bpsi": -1e-3, "rho_rx": 2e-4,
                        "rho_ry": -1e-4, "rho_rpsi": 5e-4, "v_bz": 0.1}.items():
        y0[INDEX[name]] = value
    _, states, _ = Integrator(model, 2.5e-4).run(y0, 0.0, 201, 4)  # 0.2 s, ~15 periods
    s = {name: states[:, INDEX[name]] for name in STATES}
    lever = p.q_re0 * p.R0  # lifted: the patch rides on the belt at the free radius
    kinetic = 0.5 * (
        p.m_b * (s["v_bx"] ** 2 + s["v_bz"] ** 2 + s["v_by"] ** 2)
        + p.I_by * s["v_btheta"] ** 2 + p.I_bx * (s["v_bgamma"] ** 2 + s["v_bpsi"] ** 2)
        + p.m_r * ((s["v_bx"] - lever * s["v_btheta"] + s["v_rx"]) ** 2
                   + (s["v_by"] + lever * s["v_bgamma"] + s["v_ry"]) ** 2)
        + p.I_r * (s["v_bpsi"] + s["v_rpsi"]) ** 2)
    potential = 0.5 * (
        p.c_bx0 * (s["rho_bx"] ** 2 + s["rho_bz"] ** 2) + p.c_bt0 * s["rho_btheta"] ** 2
        + p.c_by * s["rho_by"] ** 2 + p.c_bg * (s["rho_bgamma"] ** 2 + s["rho_bpsi"] ** 2)
        + p.c_rx * s["rho_rx"] ** 2 + p.c_ry * s["rho_ry"] ** 2
        + p.c_rp * s["rho_rpsi"] ** 2) - p.F_grv * s["rho_bz"]  # gravity (207) along z
    energy = kinetic + potential
    assert np.ptp(kinetic) > 0.5 * energy[0]  # it really oscillates
    # the scheme is exact for a linear system up to its finite-difference Jacobian (~1e-7);
    # a coupling that is not work-conjugate shows up at the 10 % level
    assert np.ptp(energy) < 1e-5 * energy[0]


def test_damped_free_vibration_loses_energy(tyre):
    model = make_model(tyre, rdf.flat(), LIFTED, use_mode=21)
    y0 = np.zeros(len(STATES))
    y0[INDEX["rho_bx"]] = 1e-3
    _, states, _ = Integrator(model, 2.5e-4).run(y0, 0.0, 101, 4)
    amplitude = np.abs(states[:, INDEX["rho_bx"]])
    assert amplitude[-20:].max() < 0.05 * amplitude[0]  # ζ ≈ 0.11 at 74 Hz: e^{-5.2} in 0.1 s


def test_mode_dampings_follow_the_note(tyre):
    p = SwiftParameters.from_params(tyre)
    assert p.k_bx == pytest.approx(2 * 0.113761382 * math.sqrt(p.m_b * p.c_bx0))
    assert p.k_rp == pytest.approx(2 * 0.416698821 * math.sqrt(p.I_r * p.c_rp))
    stiff = replace(p, k_bx=0.0)
    assert stiff.k_bx == 0.0 and p.undamped().k_bt == 0.0 and p.undamped().Kz == 0.0
