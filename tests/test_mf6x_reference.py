"""MF-Tyre 6.x against its stored outputs (tests/mf6x_reference.py): the speed work on
models.mf6x (and the shared models.fast_trig) changes no result beyond rounding."""

from __future__ import annotations

import numpy as np
import pytest

from tests.mf6x_reference import CASES, QUANTITIES, REFERENCE, evaluate

RTOL_OF_PEAK = 1e-12  # of each quantity's own peak over the case


@pytest.fixture(scope="module")
def stored() -> dict[str, np.ndarray]:
    with np.load(REFERENCE) as data:
        return {name: data[name] for name in data.files}


@pytest.mark.parametrize("case", list(CASES))
def test_outputs_and_intermediates_equal_the_stored_ones(case: str, stored) -> None:
    now = evaluate(case)
    names = sorted(k.split("/", 1)[1] for k in stored if k.startswith(f"{case}/"))
    assert names == sorted(now), "the quantities of the case changed"
    assert {"Fx", "Fy", "Mz", "Mx", "My"} <= set(names)
    for q in names:
        ref, new = stored[f"{case}/{q}"], now[q]
        assert new.shape == ref.shape, q
        np.testing.assert_array_equal(np.isnan(new), np.isnan(ref), err_msg=q)
        ok = ~np.isnan(ref)
        peak = float(np.max(np.abs(ref[ok]), initial=0.0))
        np.testing.assert_allclose(new[ok], ref[ok], rtol=0, atol=RTOL_OF_PEAK * peak + 1e-300,
                                   err_msg=f"{case}: {q}")


def test_the_reference_covers_the_radii_and_turn_slip(stored) -> None:
    assert "mf62_limits/Rl" in stored and "mf61_turn_slip/Mz" in stored
    assert set(QUANTITIES) >= {k.split("/", 1)[1] for k in stored}
