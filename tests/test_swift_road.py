"""SWIFT effective road input: basic functions, basic curve and two-point follower.

Numbers for the manual's 205/60 R15 (R0 = 0.3135 m, Fz0 = 4000 N, Q_A1 = 0.135228475,
Q_A2 = 0.0353429027, Q_LBF = 1, Q_LOS1 = 0.01, Q_LOS2 = 0.4, Q_LIMP1 = 0.8, Q_LIMP2 = 0),
worked out by hand:
- a(4000 N) = R0·(Q_A2 + Q_A1) = 0.3135·0.1705713777 = 0.053474 m            (231)
- λ_imp = 2·0.8·a = 0.085559 m                                                 (227)
- λ_RIGID(10 mm) = √(2·0.3135·0.01 − 0.01²) = √0.006170 = 0.078550 m           (note 2)
- λ_os(10 mm) = 0.4·λ_RIGID(0.01 − 0.003135) = 0.4·√(0.0043043 − 0.0000471) = 0.026099 m
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from models import load_tyre, rdf
from models.swift.road import (
    EffectiveRoad,
    basic_function_offset,
    rigid_wheel_length,
)
from tests.conftest import MANUAL_TYRE, PRESETS

A_NOM = 0.053474  # (231) at Fz0
SPACING_NOM = 0.085559  # (227)
LAMBDA_10MM = 0.078550
OFFSET_10MM = 0.026099


@pytest.fixture(scope="module")
def tyre():
    return load_tyre(MANUAL_TYRE)


def test_hand_computed_lengths(tyre):
    env = EffectiveRoad(rdf.step(0.01, start=1.0), tyre, 0.01)
    assert float(env.params.half_contact_length(4000.0)) == pytest.approx(A_NOM, abs=1e-6)
    assert float(env.spacing(4000.0)) == pytest.approx(SPACING_NOM, abs=1e-6)
    assert float(rigid_wheel_length(0.01, 0.3135)) == pytest.approx(LAMBDA_10MM, abs=1e-6)
    assert float(basic_function_offset(0.01, 0.3135, 0.01, 0.4)) == pytest.approx(
        OFFSET_10MM, abs=1e-6)
    # below the threshold Q_LOS1·R0 = 3.135 mm there is no offset (226)
    assert float(basic_function_offset(0.003, 0.3135, 0.01, 0.4)) == 0.0
    (length,), (offset,) = env.steps.length, env.steps.offset
    assert length == pytest.approx(LAMBDA_10MM, abs=1e-6)
    assert offset == pytest.approx(OFFSET_10MM, abs=1e-6)


def test_flat_road_has_no_effective_input(tyre):
    for road in (rdf.flat(), rdf.read_rdf(PRESETS / "roads" / "flat.rdf")):
        env = EffectiveRoad(road, tyre, 0.01)
        x = np.linspace(-5.0, 5.0, 1001)
        w, beta = env.evaluate(x, 4000.0)
        assert np.all(w == 0.0) and np.all(beta == 0.0)
        assert len(env.steps) == 0


def test_step_up_rises_over_basic_length_plus_spacing(tyre):
    h = 0.01
    env = EffectiveRoad(rdf.step(h, start=1.0), tyre, 0.01)
    x = np.linspace(0.6, 1.4, 80001)  # 10 µm resolution
    w, beta = env.evaluate(x, 4000.0)
    rising = x[(w > 1e-12) & (w < h - 1e-12)]
    assert rising[-1] - rising[0] == pytest.approx(LAMBDA_10MM + SPACING_NOM, abs=1e-4)
    # the rise ends a half spacing after the shifted step: 1.0 + λ_os + λ_imp/2 (an
    # up-step's function moves λ_os past the step, the ruling in the note)
    assert rising[-1] == pytest.approx(1.0 + OFFSET_10MM + SPACING_NOM / 2, abs=1e-4)
    assert np.all(np.diff(w) >= -1e-15)  # monotone
    assert np.all(beta >= 0.0) and beta.max() > 0.0  # going up: β > 0
    assert w[0] == 0.0 and w[-1] == pytest.approx(h, abs=1e-15)


def test_basic_function_is_a_quarter_sine_ending_at_the_shifted_step(tyre):
    env = EffectiveRoad(rdf.step(0.01, start=1.0), tyre, 0.01)
    end = 1.0 + OFFSET_10MM  # moved λ_os past the step
    start = end - LAMBDA_10MM
    xs = np.array([start, start + LAMBDA_10MM / 3, start + LAMBDA_10MM / 2, end])
    expected = 0.01 * np.sin(np.pi / 2 * np.array([0.0, 1 / 3, 1 / 2, 1.0]))
    np.testing.assert_allclose(env.basic_curve(xs), expected, atol=2e-7)


def test_step_down_is_the_mirror_image(tyre):
    env = EffectiveRoad(rdf.step(-0.01, start=1.0), tyre, 0.01)
    start = 1.0 - OFFSET_10MM  # the mirror image: starts λ_os back over the step
    xi = np.array([0.0, 0.5, 1.0])
    # 1 − cos(π/2·ξ): flat at the step, steep at the end
    expected = -0.01 * (1.0 - np.cos(np.pi / 2 * xi))
    np.testing.assert_allclose(env.basic_curve(start + xi * LAMBDA_10MM), expected, atol=2e-7)
    x = np.linspace(0.6, 1.4, 4001)
    w, beta = env.evaluate(x, 4000.0)
    assert np.all(beta <= 0.0) and beta.min() < 0.0  # coming down: β < 0
    assert w[-1] == pytest.approx(-0.01)


def test_short_cleat_is_swallowed_long_plank_is_not(tyre):
    h = 0.01
    cleat = EffectiveRoad(rdf.cleat(h, 0.05, start=1.0), tyre, 0.01)
    x = np.linspace(0.5, 1.6, 11001)
    w, beta = cleat.evaluate(x, 4000.0)
    assert 2 * A_NOM > 0.05  # the cleat is shorter than the contact length
    assert 0.5 * h < w.max() < h - 1e-4  # swallowing: the peak stays below the cleat
    peak = x[np.argmax(w)]
    assert np.all(beta[x < peak - 0.01] >= 0.0)  # going up
    assert np.all(beta[x > peak + 0.01] <= 0.0)  # coming down
    assert beta.max() > 0.0 > beta.min()
    # more load: longer contact, wider follower, more swallowing
    w_heavy, _ = cleat.evaluate(x, 8000.0)
    assert w_heavy.max() < w.max()
    plank = EffectiveRoad(rdf.plank(h, 0.5, start=1.0), tyre, 0.01)
    w_plank, _ = plank.evaluate(x, 4000.0)
    assert w_plank.max() == pytest.approx(h, abs=1e-12)


def test_zero_order_hold_of_the_manual_road(tyre):
    road = rdf.read_rdf(PRESETS / "roads" / "manual_polyline.rdf")
    env = EffectiveRoad(road, tyre)  # ROAD_INCREMENT = 0.1 from the file
    assert env.increment == pytest.approx(0.1)
    # the first steps of the manual's table (Road Property File Example)
    np.testing.assert_allclose(env.steps.x[:6], [0.5, 0.6, 1.0, 1.1, 1.4, 1.9], atol=1e-12)
    np.testing.assert_allclose(env.steps.dh[:6], [0.01, -0.01, 0.01, 0.01, -0.02, -0.02],
                               atol=1e-12)
    assert env.steps.dh.sum() == pytest.approx(0.0, abs=1e-12)  # ends where it started
    # the zero-order hold holds each sample for one increment
    assert float(env.sampled_height(0.55)) == pytest.approx(0.01)
    assert float(env.sampled_height(0.65)) == 0.0


def test_increment_below_the_manual_minimum_is_raised(tyre):
    env = EffectiveRoad(rdf.cleat(0.01, 0.05), tyre, 0.001)
    assert env.increment == 0.01 and env.increment_raised


def test_profile_arrays_match_the_road_object(tyre):
    road = rdf.cleat(0.02, 0.05, start=1.0)
    env = EffectiveRoad(road, tyre, 0.01)
    prof = EffectiveRoad.from_profile([0.0, 1.0, 1.0, 1.05, 1.05, 2.0],
                                      [0.0, 0.0, 0.02, 0.02, 0.0, 0.0], tyre, 0.01)
    x = np.linspace(0.5, 1.6, 1101)
    np.testing.assert_allclose(env.evaluate(x, 4000.0), prof.evaluate(x, 4000.0), atol=1e-15)


def test_vectorised_shapes_and_load_broadcast(tyre):
    env = EffectiveRoad(rdf.cleat(0.01, 0.05, start=1.0), tyre, 0.01)
    x = np.linspace(0.8, 1.2, 12).reshape(3, 4)
    w, beta = env.evaluate(x, 4000.0)
    assert w.shape == beta.shape == (3, 4)
    fz = np.array([2000.0, 4000.0, 6000.0])[:, None]
    w2, _ = env.evaluate(x[0], fz)
    assert w2.shape == (3, 4)
    np.testing.assert_allclose(w2[1], w[0])


def test_construction_matches_the_evaluation(tyre):
    env = EffectiveRoad(rdf.cleat(0.01, 0.05, start=1.0), tyre, 0.01)
    c = env.construction_at(0.95, 4000.0)
    w, beta = env.evaluate(0.95, 4000.0)
    assert c.w == pytest.approx(float(w)) and c.beta == pytest.approx(float(beta))
    assert c.a == pytest.approx(A_NOM, abs=1e-6)
    assert c.front[0] - c.rear[0] == pytest.approx(c.spacing)
    assert c.w == pytest.approx((c.rear[1] + c.front[1]) / 2)
    assert math.tan(c.beta) == pytest.approx((c.front[1] - c.rear[1]) / c.spacing)
    assert [f.height for f in c.basic_functions] == pytest.approx([0.01, -0.01])
    up, down = c.basic_functions
    assert up.z[0] == pytest.approx(0.0) and up.z[-1] == pytest.approx(0.01)
    assert down.z[0] == pytest.approx(0.01) and down.z[-1] == pytest.approx(0.0, abs=1e-15)
    assert up.end == pytest.approx(1.0 + OFFSET_10MM)
    np.testing.assert_allclose(c.basic_z, env.basic_curve(c.basic_x))
    assert c.window[0] <= c.basic_x[0] and c.basic_x[-1] <= c.window[1]
    assert c.sampled_z.max() == pytest.approx(0.01)
    assert c.sampled_x.shape == c.sampled_z.shape
    _, zs = c.plane()
    assert zs.mean() == pytest.approx(c.w)


def test_grid_follower_matches_the_exact_curve(tyre):
    env = EffectiveRoad(rdf.cleat(0.01, 0.05, start=1.0), tyre, 0.01)
    grid = env.grid(0.0, 2.0, 0.0005)
    spacing = float(env.spacing(4000.0))
    for x in (0.9, 0.95, 1.0, 1.05, 1.1):
        w, tan_beta, _ = grid.follower(x, spacing)
        w_exact, beta_exact = env.evaluate(x, 4000.0)
        assert w == pytest.approx(float(w_exact), abs=2e-6)
        assert math.atan(tan_beta) == pytest.approx(float(beta_exact), abs=2e-4)


def test_construction_draws_a_cleat_with_vertical_edges() -> None:
    """The drawn road keeps both heights at a vertical edge (not a ramp from height())."""
    from models.rdf import cleat
    from models.swift.road import EffectiveRoad

    road = cleat(0.01, 0.05, start=1.0)
    tyre = load_tyre(MANUAL_TYRE)
    c = EffectiveRoad(road, tyre, 0.01).construction_at(1.02, 4000.0)
    at_edge = c.road_z[np.isclose(c.road_x, 1.0)]
    np.testing.assert_allclose(sorted(at_edge), [0.0, 0.01], atol=1e-12)
    at_end = c.road_z[np.isclose(c.road_x, 1.05)]
    np.testing.assert_allclose(sorted(at_end), [0.0, 0.01], atol=1e-12)


def test_zero_contact_length_reads_the_basic_curve_and_its_slope(tyre):
    """a = 0 (after lift-off): the follower points meet (MIN_FOLLOWER_SPACING apart), so w is
    the basic curve and β its slope. The 10 mm up-step at 1.0 m: its quarter sine runs from
    1.0 + λ_os − λ_bf = 0.947549 m over λ_bf = 0.078550 m; half way, ξ = ½:
    z = 10 mm·sin(π/4) = 7.07107 mm, dz/dx = 10 mm·π/(2·λ_bf)·cos(π/4) = 0.141410."""
    env = EffectiveRoad(rdf.step(0.01, start=1.0), tyre, 0.01)
    x = 1.0 + OFFSET_10MM - LAMBDA_10MM / 2
    w, beta = env.evaluate_at_length(x, 0.0)
    assert float(w) == pytest.approx(0.00707107, abs=1e-7)
    assert float(beta) == pytest.approx(math.atan(0.141410), abs=2e-5)
    grid = env.grid(0.8, 1.1, 0.0005)  # the simulation's table: the same, to its grid
    w_grid, tan_beta, _ = grid.follower(x, 0.0)
    assert w_grid == pytest.approx(0.00707107, abs=2e-6)
    assert tan_beta == pytest.approx(0.141410, abs=1e-3)
