"""The SWIFT rig gives the results it gave before its speed work (issue 10), to round-off.

Every case of :mod:`tests.swift_reference` (the benchmark's runs, the presets' cleats, step,
plank and polyline at 5–20 m/s, and the load rig, driven rim, mirrored mode and 40 m/s
paths) is rerun and each stored trace compared to ≤ 1e-7 of its peak; the step counts,
slip-force refreshes and Jacobian updates must be the same, and so must the guard marks.
"""

from __future__ import annotations

import numpy as np
import pytest

from models import load_tyre
from tests.swift_reference import CASES, REFERENCE, STATS, TRACES, TYRE, arrays, run_case

# Of each trace's peak |value|. The speed work kept results bit-identical here; a 1-ulp change
# of the start state already moves Fy and Mz by ~1e-9 of their peaks, so 1e-7 leaves room for
# another CPU's rounding while any change of a term of the physics shows by orders more.
RELATIVE = 1e-7


@pytest.fixture(scope="module")
def reference():
    with np.load(REFERENCE) as stored:
        return {key: stored[key] for key in stored.files}


@pytest.fixture(scope="module")
def tyre():
    return load_tyre(TYRE)


def test_reference_covers_every_case(reference):
    assert {key.split("/")[0] for key in reference} == set(CASES)


@pytest.mark.parametrize("name", list(CASES))
def test_run_matches_reference(name, reference, tyre):
    now = arrays(run_case(name, tyre))
    stats = dict(zip(STATS, now["stats"].tolist(), strict=True))
    assert stats == dict(zip(STATS, reference[f"{name}/stats"].tolist(), strict=True))
    np.testing.assert_array_equal(now["guard_masks"], reference[f"{name}/guard_masks"])
    for trace in TRACES:
        old = reference[f"{name}/{trace}"]
        assert now[trace].shape == old.shape, trace
        peak = float(np.max(np.abs(old)))
        error = float(np.max(np.abs(now[trace] - old)))
        assert error <= RELATIVE * peak + 1e-300, (
            f"{name} {trace}: differs by {error:.3g} (peak {peak:.3g}, "
            f"{error / peak if peak else float('inf'):.3g} of it)")

