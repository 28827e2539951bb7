"""The contact length (231) in the rig: at the current load, swallowing at speed, a stable
enveloping loop.

Hand values for the manual's example (R0 = 0.3135 m, Fz0 = 4000 N, Q_A1 = 0.135228475,
Q_A2 = 0.0353429027), (231) with Fz/Fz0:
- 4000 N: a = 0.3135·(0.0353429 + 0.1352285) = 0.3135·0.1705714 = 53.4741 mm
- 6000 N: a = 0.3135·(0.0353429·1.5 + 0.1352285·√1.5) = 0.3135·0.2186349 = 68.5420 mm
"""

from __future__ import annotations

import numpy as np
import pytest

from models import load_tyre, rdf
from models.swift.integrate import Integrator, long_step_ticks, step_size
from models.swift.model import INDEX
from models.swift.simulate import make_model, simulate
from tests.conftest import MANUAL_TYRE, PRESETS

A_4000 = 0.0534741
A_6000 = 0.0685420


@pytest.fixture(scope="module")
def tyre():
    return load_tyre(MANUAL_TYRE)


@pytest.mark.parametrize("speed", [1.0, 20.0, 40.0])
def test_contact_length_is_231_at_the_load_at_any_speed(tyre, speed):
    """Steady rolling: a is (231) at the load, whatever the speed (Q_V2 stiffens the tyre
    2.5× at 10 m/s, but the load, not the deflection, sets the contact length)."""
    nominal = simulate(tyre, rdf.flat(), speed=speed, duration=0.002)
    assert nominal["Fn"][0] == pytest.approx(4000.0, rel=1e-9)
    assert nominal["a"][-1] == pytest.approx(A_4000, abs=1e-7)
    heavy = simulate(tyre, rdf.flat(), speed=speed, duration=0.002, load=6000.0)
    assert heavy["Fn"][0] == pytest.approx(6000.0, rel=1e-9)
    assert heavy["a"][-1] == pytest.approx(A_6000, abs=1e-7)


@pytest.mark.parametrize("speed", [5.0, 20.0])
def test_the_10mm_cleat_is_swallowed_at_5_and_20_m_s(tyre, speed):
    """The 10 mm × 50 mm cleat is shorter than the contact (2a ≈ 107 mm): the peak of w
    stays clearly below its height, also at speed."""
    road = rdf.read_rdf(PRESETS / "roads" / "cleat_10x50mm.rdf")  # base from 1.00 to 1.05 m
    run = simulate(tyre, road, speed=speed, duration=0.5 / speed, x0=0.75, increment=0.01)
    assert run["a"][0] == pytest.approx(A_4000, abs=1e-7)
    peak = run["w"].max()
    assert 0.004 < peak < 0.0085, peak


def loop_gains(tyre, run, road) -> np.ndarray:
    """Gain G of the loop a → λ_imp (227) → w → load → a (231) at every output sample.

    The FLT_A filter da/dt = FLT_A·(a_target − a) linearises to FLT_A·(G − 1): G > 1 makes
    a run away (the follower snaps ahead); G = 1 + (∂ȧ/∂a)/FLT_A with the other states held.
    """
    duration = float(run["t"][-1])
    model = make_model(tyre, road, run.rig, duration=duration, increment=run.increment)
    h = step_size(run.speed, 1e-3)
    every = round(1e-3 / h)
    integrator = Integrator(model, h, coarse=long_step_ticks(h, every))
    t, states, _ = integrator.run(run.initial_state, 0.0, len(run), every)
    i, da, flt_a = INDEX["a"], 1e-6, model.p.flt_a
    gains = []
    for tk, y in zip(t, states, strict=True):
        up = y.copy()
        up[i] += da
        slope = (model.rhs(tk, up.tolist())[i] - model.rhs(tk, y.tolist())[i]) / da
        gains.append(1.0 + slope / flt_a)
    return np.array(gains)


@pytest.mark.parametrize(("name", "a_max"), [("cleat_10x50mm.rdf", 1.8 * A_4000),
                                             ("cleat_20x50mm.rdf", None)])
def test_the_enveloping_loop_stays_stable_at_speed(tyre, name, a_max):
    """At 20 m/s the residual spring is ≈ 14× stiffer than at standstill (Q_V2 and the
    series belt): with the contact length at the raw normal force the loop gain exceeds 2
    and the follower snaps ahead of the cleat (model.CONTACT_LENGTH_LOAD). Here it stays
    below 1 all the way over the cleat."""
    road = rdf.read_rdf(PRESETS / "roads" / name)
    run = simulate(tyre, road, speed=20.0, duration=0.025, x0=0.8, increment=0.01)
    gains = loop_gains(tyre, run, road)
    assert gains.max() > 0.1  # the front follower did climb the cleat's basic curve
    assert gains.max() < 0.9
    if a_max is not None:  # the run-away follower stretches a to ≈ 157 mm here
        assert run["a"].max() < a_max
