"""The SWIFT rig in the situations the other tests leave out: bottoming within a run,
USE_MODE 23 with a slip angle, and the load mode (soft suspension) over a cleat."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from models import load_tyre, rdf
from models.swift.integrate import Integrator, step_size
from models.swift.model import OUTPUTS
from models.swift.parameters import SwiftParameters
from models.swift.simulate import make_model, simulate
from tests.conftest import MANUAL_TYRE, PRESETS


@pytest.fixture(scope="module")
def tyre():
    return load_tyre(MANUAL_TYRE)


# --- bottoming (Fig. 42) ---------------------------------------------------------------
def test_a_tall_cleat_bottoms_the_tyre_on_the_rim(tyre):
    """A 130 mm × 400 mm block at 2 m/s with the axle held at its height: the loaded radius
    falls below RIM_RADIUS + BOTTOM_OFFST = 0.19 + 0.01 = 0.2 m, and where the bottoming
    spring BOTTOM_STIFF·(0.2 m − R_l) = 2·10⁶ N/m·(0.2 m − R_l) carries more than the tyre
    (by more than half the BOTTOM_TRNSF band) the normal force *is* that spring."""
    p = SwiftParameters.from_params(tyre)
    assert (p.rim_radius, p.bottom_offst, p.bottom_stiff) == (0.19, 0.01, 2.0e6)
    road = rdf.cleat(0.13, 0.4, start=1.0)
    kw = {"speed": 2.0, "duration": 0.4, "x0": 0.4, "increment": 0.01, "use_mode": 21}
    run = simulate(tyre, road, **kw)
    soft = simulate(tyre, road, **kw, params=replace(p, bottom_stiff=0.0))
    Rl, Fn = run["Rl"], run["Fn"]
    spring = 2.0e6 * (0.2 - Rl)
    deepest = int(np.argmin(Rl))
    assert Rl[deepest] < 0.2 - 0.02  # 20 mm into the bottoming zone
    assert Fn[deepest] == pytest.approx(spring[deepest], rel=1e-9)
    on_spring = np.isclose(Fn, spring, rtol=1e-9, atol=0.0)
    assert on_spring.sum() > 20
    # there the force grows with the spring's own stiffness, 2·10⁶ N/m (the tyre: ≈ 0.4·10⁶)
    slope = np.polyfit(Rl[on_spring], Fn[on_spring], 1)[0]
    assert slope == pytest.approx(-2.0e6, rel=1e-9)
    # and Fz shows it: well above the same run without the bottoming spring
    assert run["Fz"].max() > 1.2 * soft["Fz"].max()
    # up to the first contact of the rim the two runs are the same run
    first = int(np.argmax(Rl < 0.2 + 0.5 * p.bottom_trnsf / p.bottom_stiff))
    assert first > 50
    np.testing.assert_allclose(run["Fz"][:first], soft["Fz"][:first], rtol=1e-9)


# --- USE_MODE 23: in-plane and out-of-plane, uncombined ---------------------------------
def test_use_mode_23_settles_to_the_uncombined_mf_steady_state(tyre):
    """A slip angle of 0.03 rad switched on in free rolling at 10 m/s: Fy builds up from 0
    (transient), and after 0.6 s Fy, Mz and Fx are those of MF-Tyre USE_MODE 3 (pure slip,
    no combined-slip weighting) at the contact's load and slips — not of USE_MODE 4."""
    free = simulate(tyre, rdf.flat(), speed=10.0, duration=0.001, use_mode=23)
    assert free["Fy"][0] == 0.0
    rig = replace(free.rig, slip_angle=0.03)
    model = make_model(tyre, rdf.flat(), rig, use_mode=23, duration=0.6)
    h = step_size(10.0, 1e-3)
    _, _, out = Integrator(model, h).run(free.initial_state, 0.0, 601, round(1e-3 / h))
    o = {name: out[:, i] for i, name in enumerate(OUTPUTS)}
    Fy = o["Fy"]
    assert Fy[0] == 0.0 and Fy[20] < 0.0 and abs(Fy[20]) < 0.6 * abs(Fy[-1])
    end = {name: o[name][-1] for name in o}
    assert end["alpha"] == pytest.approx(0.03, abs=1e-5)  # the contact reached the rig's α
    uncombined = tyre.evaluate(end["Fn"], end["kappa"], end["alpha"], 0.0, Vx=rig.Vx,
                               use_mode=3)
    combined = tyre.evaluate(end["Fn"], end["kappa"], end["alpha"], 0.0, Vx=rig.Vx,
                             use_mode=4)
    assert end["Fy"] == pytest.approx(float(uncombined.Fy), rel=1e-4)
    assert end["Mz"] == pytest.approx(float(uncombined.Mz), rel=1e-4)
    assert end["Fx_contact"] == pytest.approx(float(uncombined.Fx), rel=1e-6)
    assert abs(float(combined.Fx) - float(uncombined.Fx)) > 1.0  # the modes do differ here
    assert Fy[-1] < -1000.0  # α > 0 gives Fy < 0 (ISO)


# --- load mode: constant load through the soft suspension --------------------------------
@pytest.fixture(scope="module")
def load_run(tyre):
    road = rdf.read_rdf(PRESETS / "roads" / "cleat_20x50mm.rdf")  # base from 1.00 to 1.05 m
    kw = {"speed": 5.0, "duration": 0.8, "x0": 0.7, "increment": 0.01, "use_mode": 21}
    loaded = simulate(tyre, road, load=4000.0, **kw)
    held = simulate(tyre, road, height=loaded.rig.height, **kw)
    return loaded, held


def test_load_mode_gives_way_over_the_cleat_and_settles(load_run):
    loaded, held = load_run
    assert loaded.mode == "load" and held.mode == "height"
    z = loaded["z_axle"] - loaded.rig.height  # from the spring's static position
    assert loaded["Fz"][0] == pytest.approx(4000.0, rel=1e-9) and z[0] == pytest.approx(0.0)
    # the axle rises over the cleat, later than the road under it, and comes back
    assert z.max() > 0.01
    assert loaded["x"][np.argmax(z)] > 1.0
    assert z[-1] == pytest.approx(0.0, abs=1e-5)
    assert loaded["Fz"][-1] == pytest.approx(4000.0, abs=0.1)
    # so the contact force peaks lower than with the axle held at the same height
    assert loaded["Fz"].max() < 0.95 * held["Fz"].max()
    assert np.ptp(held["z_axle"]) == 0.0


def test_load_mode_impulse_balance(load_run):
    """From rest to rest the wheel's vertical momentum does not change, so the extra road
    impulse ∫(Fz − F_static) dt equals the suspension's ∫(k·z + c·ż) dt = k·∫z dt + c·Δz
    (k = 20 kN/m, c = 1500 N·s/m, the rig's defaults): the load reaches the axle."""
    loaded, _ = load_run
    t = loaded["t"]
    z = loaded["z_axle"] - loaded.rig.height
    road = np.trapezoid(loaded["Fz"] - 4000.0, t)
    suspension = 20000.0 * np.trapezoid(z, t) + 1500.0 * (z[-1] - z[0])
    assert road > 5.0  # the cleat pushes the wheel up
    assert road == pytest.approx(suspension, rel=0.02)
