"""SwiftModel.level_between: where the integrator may take its long steps (issue 10)."""

from __future__ import annotations

import numpy as np

from models import load_tyre, rdf
from models.swift.model import Rig
from models.swift.road import EffectiveRoad
from models.swift.simulate import make_model
from tests.conftest import MANUAL_TYRE, PRESETS


def test_level_only_where_the_basic_curve_is_flat():
    tyre = load_tyre(MANUAL_TYRE)
    road = rdf.read_rdf(PRESETS / "roads" / "cleat_10x50mm.rdf")  # cleat 1.00–1.05 m
    model = make_model(tyre, road, Rig(speed=10.0, x0=0.5), increment=0.01)
    # where the basic curve rises and falls, from the construction itself
    xs = np.arange(0.0, 2.0, 1e-4)
    z = EffectiveRoad(road, tyre, 0.01).basic_curve(xs)
    moving = xs[np.flatnonzero(np.diff(z) != 0.0)]
    first, last = float(moving.min()), float(moving.max())
    assert 0.8 < first < 1.0 < 1.05 < last < 1.3
    assert model.level_between(0.2, first - 0.01)
    assert model.level_between(last + 0.01, 1.9)
    assert not model.level_between(first - 0.01, first + 0.01)
    assert not model.level_between(last - 0.01, last + 0.01)
    assert not model.level_between(0.2, 1.9)
    # beyond either end of the tabulated grid the curve is held level
    assert model.level_between(-100.0, -50.0)
    assert model.level_between(50.0, 100.0)
