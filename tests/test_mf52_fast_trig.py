"""The half-angle sine and cosine (models.fast_trig) agree with numpy's to rounding."""

from __future__ import annotations

import numpy as np

from models import fast_trig, magic


def test_sin_cos_from_the_half_angle_tangent() -> None:
    rng = np.random.default_rng(3)
    x = np.concatenate([rng.uniform(-4.0, 4.0, 200_000), rng.uniform(-1e6, 1e6, 1000),
                        [0.0, -0.0, np.pi, -np.pi, np.pi / 2, 1e-300, 3.0 * np.pi]])
    np.testing.assert_allclose(fast_trig.sin_half_tan(x), np.sin(x), rtol=0, atol=1e-15)
    np.testing.assert_allclose(fast_trig.cos_half_tan(x), np.cos(x), rtol=0, atol=1e-15)
    assert np.isfinite(fast_trig.cos_half_tan(x)).all()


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
