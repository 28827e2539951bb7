"""The half-angle sine and cosine (models.fast_trig) agree with numpy's to rounding."""

from __future__ import annotations

import numpy as np
import pytest

from models import fast_trig, magic


@pytest.mark.parametrize("half_angle", [True, False])
def test_sin_cos_from_the_half_angle_tangent(half_angle: bool) -> None:
    """Both paths (the half angle, numpy's own sine) agree with numpy to rounding."""
    rng = np.random.default_rng(3)
    x = np.concatenate([rng.uniform(-4.0, 4.0, 200_000), rng.uniform(-1e6, 1e6, 1000),
                        [0.0, -0.0, np.pi, -np.pi, np.pi / 2, 1e-300, 3.0 * np.pi]])
    kw = {"half_angle": half_angle}
    np.testing.assert_allclose(fast_trig.sin_half_tan(x, **kw), np.sin(x), rtol=0, atol=1e-15)
    np.testing.assert_allclose(fast_trig.cos_half_tan(x, **kw), np.cos(x), rtol=0, atol=1e-15)
    assert np.isfinite(fast_trig.cos_half_tan(x, **kw)).all()
    C, y = rng.uniform(0.5, 2.5, x.size), rng.uniform(-50.0, 50.0, x.size)
    for C_ in (C, 1.3):
        np.testing.assert_allclose(fast_trig.sin_c_arctan(C_, y, **kw),
                                   np.sin(C_ * np.arctan(y)), rtol=0, atol=1e-15)
        np.testing.assert_allclose(fast_trig.cos_c_arctan(C_, y, **kw),
                                   np.cos(C_ * np.arctan(y)), rtol=0, atol=1e-15)
    assert fast_trig.sin_c_arctan(1.3, 0.4, **kw) == pytest.approx(np.sin(1.3 * np.arctan(0.4)),
                                                                   abs=1e-15)
    y_in = y.copy()
    fast_trig.sin_c_arctan(C, y, **kw)
    np.testing.assert_array_equal(y, y_in)  # the inputs are never written


def test_the_path_follows_numpys_dispatch_report() -> None:
    """HALF_ANGLE is True exactly where numpy's float64 tan has a SIMD kernel here."""
    introspect = pytest.importorskip("numpy.lib.introspect")
    kernels = introspect.opt_func_info(func_name="^tan$", signature="float64")["tan"]
    current = next(iter(kernels.values()))["current"]
    assert fast_trig.HALF_ANGLE is (not current.startswith("baseline"))


def test_magic_formula_matches_the_plain_one() -> None:
    """(12), (13) with the half-angle forms equal models.magic's up to rounding."""
    rng = np.random.default_rng(4)
    n = 100_000
    B, C = rng.uniform(0.1, 30, n), rng.uniform(0.5, 2.5, n)
    D, E = rng.uniform(-5000, 5000, n), rng.uniform(-10, 1, n)
    x = rng.uniform(-2, 2, n)
    np.testing.assert_array_equal(fast_trig.magic_argument(B, E, x), magic.magic_argument(B, E, x))
    assert fast_trig.magic_argument(2.0, 0.5, 0.3) == magic.magic_argument(2.0, 0.5, 0.3)
    np.testing.assert_array_equal(fast_trig.magic_argument(B[:5], 0.5, x[0]),
                                  magic.magic_argument(B[:5], 0.5, x[0]))
    np.testing.assert_allclose(fast_trig.magic_sine(B, C, D, E, x),
                               magic.magic_sine(B, C, D, E, x), rtol=0, atol=1e-11)
    np.testing.assert_allclose(fast_trig.magic_cosine(B, C, D, E, x),
                               magic.magic_cosine(B, C, D, E, x), rtol=0, atol=1e-11)
