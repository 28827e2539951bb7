"""The effective road's two invariants (../shared/notes/swift.md, step 4, the ruling), at
constant Fz, and the numbers the issue gives for the example tyre.

(a) fore-aft symmetry: a road mirrored about a multiple of half the increment gives the
    mirrored w and −β — exactly (to rounding) for piecewise-constant roads whose edges lie
    on the sampling grid, within max|dw/dx|·Δ on sloped roads (the zero-order hold);
(b) w = 0 and β = 0 until the loaded tyre's undeformed contour (radius R0 about the axle at
    the loaded height at standstill, (217)–(220) at Ω = 0) reaches the step's true edge,
    for 2–8 kN and steps of 5, 10, 20, 40 mm.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from models import load_tyre, rdf
from models.swift.parameters import SwiftParameters
from models.swift.road import EffectiveRoad
from models.swift.vertical import free_radius, overall_deflection
from tests.conftest import MANUAL_TYRE, PRESETS

DX = 0.01  # the sampling increment of these tests [m]


@pytest.fixture(scope="module")
def tyre():
    return load_tyre(MANUAL_TYRE)


def staircase(edges: list[int], levels: list[float]) -> tuple[np.ndarray, np.ndarray]:
    """Polyline of a piecewise-constant road: level 0, then levels[i] from edges[i]·DX on
    (vertical edges: x repeated), flat to ±5 m."""
    xs, zs, z = [-5.0], [0.0], 0.0
    for k, level in zip(edges, levels, strict=True):
        e = round(k * DX, 12)  # on the sampling grid, as the sampler computes it
        xs += [e, e]
        zs += [z, level]
        z = level
    xs.append(5.0)
    zs.append(z)
    return np.array(xs), np.array(zs)


def mirrored(x: np.ndarray, z: np.ndarray, twice_c: float) -> tuple[np.ndarray, np.ndarray]:
    """The road mirrored about c = twice_c/2: x → 2c − x (order reversed)."""
    return np.round(twice_c - x[::-1], 12), z[::-1].copy()


@settings(max_examples=40, deadline=None)
@given(
    edges=st.lists(st.integers(80, 220), min_size=1, max_size=8, unique=True).map(sorted),
    heights=st.lists(st.floats(-0.03, 0.03, allow_nan=False), min_size=8, max_size=8),
    m=st.integers(250, 350),
    fz=st.sampled_from([2000.0, 4000.0, 8000.0]),
)
def test_a_mirrored_staircase_gives_the_mirrored_w_and_minus_beta(edges, heights, m, fz):
    tyre = load_tyre(MANUAL_TYRE)
    x, z = staircase(edges, heights[: len(edges)])
    twice_c = m * DX  # c = m·Δ/2, a multiple of half the increment
    xm, zm = mirrored(x, z, twice_c)
    road = EffectiveRoad.from_profile(x, z, tyre, DX)
    image = EffectiveRoad.from_profile(xm, zm, tyre, DX)
    u = np.linspace(-1.2, 1.2, 2401) + 0.000137  # off the grid nodes too
    w, beta = road.evaluate(twice_c / 2 + u, fz)
    w_m, beta_m = image.evaluate(twice_c / 2 - u, fz)
    np.testing.assert_allclose(w_m, w, rtol=0, atol=1e-12)
    np.testing.assert_allclose(beta_m, -beta, rtol=0, atol=1e-9)


def test_a_symmetric_cleat_gives_symmetric_w_and_antisymmetric_beta(tyre):
    road = EffectiveRoad(rdf.cleat(0.01, 0.05, start=1.0), tyre, DX)  # centre 1.025 m
    u = np.linspace(0.0, 0.3, 3001)
    w_ahead, b_ahead = road.evaluate(1.025 + u, 4000.0)
    w_back, b_back = road.evaluate(1.025 - u, 4000.0)
    np.testing.assert_allclose(w_back, w_ahead, rtol=0, atol=1e-12)
    np.testing.assert_allclose(b_back, -b_ahead, rtol=0, atol=1e-9)
    assert w_ahead.max() > 0.006 and b_ahead.min() < 0.0  # it does rise and fall


@pytest.mark.parametrize("increment", [0.1, 0.01])
def test_the_sloped_manual_road_is_symmetric_within_the_hold_bound(tyre, increment):
    road = rdf.read_rdf(PRESETS / "roads" / "manual_polyline.rdf")
    x, z = np.asarray(road.x), np.asarray(road.z_left)
    twice_c = 4.1  # c = 2.05 m, a multiple of half of both increments
    xm, zm = mirrored(x, z, twice_c)
    env = EffectiveRoad.from_profile(x, z, tyre, increment)
    image = EffectiveRoad.from_profile(xm, zm, tyre, increment)
    s = np.linspace(0.0, 4.1, 8201)
    w, _ = env.evaluate(s, 4000.0)
    w_m, _ = image.evaluate(twice_c - s, 4000.0)
    bound = np.max(np.abs(np.gradient(w, s))) * increment
    assert np.max(np.abs(w_m - w)) <= bound + 1e-12
    assert np.max(np.abs(w_m - w)) > 0.0  # not exact here: the hold breaks it
    assert np.ptp(w) > 0.01


def contour_distance(p: SwiftParameters, fz: float, h: float) -> float:
    """Distance before the edge where the circle of radius R0 about the axle at the loaded
    height at standstill ((217)–(220) at Ω = 0, no slip forces) meets the step's corner."""
    axle = float(free_radius(0.0, p)) - overall_deflection(fz, 1.0, p)
    return math.sqrt(p.R0**2 - (axle - h) ** 2)


@pytest.mark.parametrize("fz", [2000.0, 4000.0, 6000.0, 8000.0])
@pytest.mark.parametrize("h", [0.005, 0.01, 0.02, 0.04])
def test_w_stays_zero_until_the_undeformed_contour_reaches_the_edge(tyre, fz, h):
    p = SwiftParameters.from_params(tyre)
    reach = contour_distance(p, fz, h)
    env = EffectiveRoad(rdf.step(h, start=1.0), tyre, DX)
    x = np.linspace(1.0 - reach - 0.3, 1.0 - reach, 30001)
    w, beta = env.evaluate(x, fz)
    assert np.all(w == 0.0) and np.all(beta == 0.0)
    # and it does start before the edge (the enveloping tyre feels the step early)
    w_edge, _ = env.evaluate(np.array([1.0]), fz)
    assert w_edge[0] > 0.0


def test_the_contour_and_the_first_rise_at_4_kN_are_the_notes_numbers(tyre):
    """Note step 4: w starts 85/95/112/137 mm before a 5/10/20/40 mm step at 4 kN; the
    contour reaches it at 129/139/158/188 mm."""
    p = SwiftParameters.from_params(tyre)
    for h, starts, contour in ((0.005, 85, 129), (0.01, 95, 139), (0.02, 112, 158),
                               (0.04, 137, 188)):
        env = EffectiveRoad(rdf.step(h, start=1.0), tyre, DX)
        x = np.linspace(0.7, 1.0, 300001)
        w, _ = env.evaluate(x, 4000.0)
        first = 1.0 - x[np.flatnonzero(w > 0.0)[0]]
        assert first * 1e3 == pytest.approx(starts, abs=0.6)
        assert contour_distance(p, 4000.0, h) * 1e3 == pytest.approx(contour, abs=0.6)


@pytest.mark.parametrize(("length", "peak"), [(0.02, 4.5), (0.05, 6.4)])
def test_peak_w_over_the_10mm_cleats(tyre, length, peak):
    env = EffectiveRoad(rdf.cleat(0.01, length, start=1.0), tyre, DX)
    w, _ = env.evaluate(np.linspace(0.7, 1.4, 70001), 4000.0)
    assert w.max() * 1e3 == pytest.approx(peak, abs=0.3)


def test_a_10mm_step_rises_over_the_basic_length_plus_the_follower_spacing(tyre):
    """λ_bf + λ_imp = 78.6 + 85.6 ≈ 164 mm at 4 kN (note step 4)."""
    env = EffectiveRoad(rdf.step(0.01, start=1.0), tyre, DX)
    x = np.linspace(0.7, 1.3, 600001)
    w, _ = env.evaluate(x, 4000.0)
    rising = x[(w > 0.0) & (w < 0.01 - 1e-15)]
    assert (rising[-1] - rising[0]) * 1e3 == pytest.approx(164.1, abs=0.5)
