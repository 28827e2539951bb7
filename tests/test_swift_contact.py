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


@pytest.mark.parametrize("speed", [20.0, 40.0])
@pytest.mark.parametrize(("name", "a_max"), [("cleat_10x50mm.rdf", 1.3 * A_4000),
                                             ("cleat_20x50mm.rdf", 1.6 * A_4000)])
def test_the_enveloping_loop_stays_stable_at_speed(tyre, name, a_max, speed):
    """model.CONTACT_LENGTH_LOAD = 'normal force': (231) at the raw normal force. With Q_V2
    taken as printed the loop gain exceeded 2 at 20 m/s and the follower snapped ahead of
    the cleat (a → 157 mm on the 10 mm one, 373 mm on the 20 mm one); with the ruling's
    speed term it stays below 0.5 all the way over the cleat, also at 40 m/s (measured
    0.19–0.28, see the comment at CONTACT_LENGTH_LOAD)."""
    from models.swift import model

    assert model.CONTACT_LENGTH_LOAD == "normal force"
    road = rdf.read_rdf(PRESETS / "roads" / name)
    run = simulate(tyre, road, speed=speed, duration=0.5 / speed, x0=0.8, increment=0.01)
    gains = loop_gains(tyre, run, road)
    assert gains.max() > 0.1  # the front follower did climb the cleat's basic curve
    assert gains.max() < 0.5
    assert run["a"].max() < a_max


# --- the FLT_A filter ---------------------------------------------------------------------
def test_contact_length_follows_the_normal_force_through_the_flt_a_lag(tyre):
    """The axle dropped by 5 mm at t = 0 (rim spin held, flat road): the normal force jumps
    and rings with the belt, and a follows (231) at it through the first-order lag of
    bandwidth FLT_A = 2000 rad/s. Checked against the lag's own solution over the sampled
    normal force, a(k+1) = a*(k+½) + (a(k) − a*(k+½))·exp(−FLT_A·Δt), Δt = 50 µs, a* the
    hand formula (231) at F_n; and the run ends at (231) at its steady load."""
    from dataclasses import replace

    from models.swift.model import OUTPUTS

    free = simulate(tyre, rdf.flat(), speed=10.0, duration=0.001, spin="driven", use_mode=21)
    lower = free.rig.height - 0.005
    after = simulate(tyre, rdf.flat(), speed=10.0, duration=0.001, spin="driven",
                     omega=free["omega"][0], height=lower, use_mode=21)
    fz = after["Fn"][0] / 4000.0
    a_end = 0.3135 * (0.0353429027 * fz + 0.135228475 * np.sqrt(fz))  # (231)
    assert after["a"][0] == pytest.approx(a_end, abs=1e-9)
    model = make_model(tyre, rdf.flat(), replace(free.rig, height=lower), use_mode=21,
                       duration=0.01)
    h = step_size(10.0, 5e-5)
    t, states, out = Integrator(model, h).run(free.initial_state, 0.0, 101, round(5e-5 / h))
    a = states[:, INDEX["a"]]
    assert a[0] == pytest.approx(A_4000, abs=1e-7) and a_end > 1.1 * A_4000
    fn = out[:, OUTPUTS.index("Fn")] / 4000.0
    target = 0.3135 * (0.0353429027 * fn + 0.135228475 * np.sqrt(fn))  # (231) at F_n
    assert np.ptp(target[1:]) > 0.1 * (a_end - A_4000)  # the normal force does ring
    decay = np.exp(-2000.0 * 5e-5)
    lag = [a[0]]
    for k in range(len(t) - 1):
        mid = 0.5 * (target[k] + target[k + 1])
        lag.append(mid + (lag[-1] - mid) * decay)
    np.testing.assert_allclose(a, lag, atol=0.02 * (a_end - A_4000))


# --- (234)–(235): the longitudinal contact damping -------------------------------------------
def tau_235(V: float) -> float:
    """(235): k_cx/c_cx = Q_KC1/(1 + Q_KC2·|Vx|), Q_KC1 = 0.106328549 s, Q_KC2 = 6.6668 s/m."""
    return 0.106328549 / (1.0 + 6.6668 * V)


def test_contact_damping_passes_a_slip_step_through_at_once(tyre):
    """(234) with a step in the slip velocity V_c,sx: the damper k_cx moves κ at once by
    τ·ΔV/(σc + τ·|Vx|) — of the final change ΔV/|Vx| the fraction τ·V/(σc + τ·V). The
    rim driven 0.2 % faster from t = 0 steps V_c,sx by −Re·ΔΩ, and in the steady state
    κ = (Re·Ω − V)/V (9), so the final change is Re·ΔΩ/V. At 1 m/s,
    τ = 0.106328549/7.6668 = 13.8687 ms; σc = m·a (232) with m = 1 − Q_AMIN/2 = 0.85 at
    zero slip (233): 0.85·53.4741 = 45.453 mm; fraction 13.8687/59.322 = 0.23379.
    Without the damping (Q_KC1 = 0) κ starts where it was."""
    from dataclasses import replace

    from models.swift.model import OUTPUTS
    from models.swift.parameters import SwiftParameters

    assert tau_235(1.0) == pytest.approx(0.0138687, rel=1e-5)
    base = SwiftParameters.from_params(tyre)
    fractions = []
    for params in (base, replace(base, q_kc1=0.0)):
        free = simulate(tyre, rdf.flat(), speed=1.0, duration=0.001, spin="driven",
                        use_mode=21, params=params)
        y0 = free.initial_state.copy()
        y0[INDEX["omega"]] *= 1.002  # the rim driven 0.2 % faster from t = 0
        model = make_model(tyre, rdf.flat(), free.rig, use_mode=21, params=params)
        h = step_size(1.0, 1e-3)
        _, _, out = Integrator(model, h).run(y0, 0.0, 2, round(1e-3 / h))
        kappa, Re = out[:, OUTPUTS.index("kappa")], out[:, OUTPUTS.index("Re")]
        final = Re[0] * (y0[INDEX["omega"]] - free["omega"][0]) / 1.0
        fractions.append((kappa[0] - free["kappa"][0]) / final)
    assert fractions[0] == pytest.approx(0.23379, rel=0.01)
    assert abs(fractions[1]) < 1e-9


def lightest_in_plane_mode(tyre, speed: float, params) -> float:
    """Damping ratio of the lowest in-plane vibration mode (rim spin against the tyre,
    ≈ 25–30 Hz with the free rim) of the rig linearised in steady free rolling."""
    from models.swift.integrate import numerical_jacobian

    run = simulate(tyre, rdf.flat(), speed=speed, duration=0.001, use_mode=21, params=params)
    model = make_model(tyre, rdf.flat(), run.rig, use_mode=21, params=params)
    y = run.initial_state
    model.rhs(0.0, y.tolist())
    model.slip.refresh(*model.probe[:3])
    ev = np.linalg.eigvals(numerical_jacobian(model.rhs, 0.0, y, frozen=model.frozen(),
                                              central=True))
    ev = ev[ev.imag > 2.0 * np.pi * 10.0]
    lowest = ev[np.argmin(np.abs(ev))]
    assert 20.0 < abs(lowest) / (2.0 * np.pi) < 35.0
    return float(-lowest.real / abs(lowest))


def test_contact_damping_matters_at_low_speed(tyre):
    """The manual: (234)–(235) "increase damping at lower speeds". The relaxation alone
    damps the wheel's spin mode less and less as V → 0 (σc/V grows); the damper k_cx does
    not fade: at 1 m/s it more than doubles the damping ratio, at 10 m/s it adds little."""
    from dataclasses import replace

    from models.swift.parameters import SwiftParameters

    base = SwiftParameters.from_params(tyre)
    undamped = replace(base, q_kc1=0.0)
    slow = lightest_in_plane_mode(tyre, 1.0, base), lightest_in_plane_mode(tyre, 1.0,
                                                                            undamped)
    fast = lightest_in_plane_mode(tyre, 10.0, base), lightest_in_plane_mode(tyre, 10.0,
                                                                             undamped)
    assert slow[0] > 2.0 * slow[1]
    assert fast[0] < 1.25 * fast[1]
    assert slow[1] < fast[1]  # without it the mode is least damped at low speed
