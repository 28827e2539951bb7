"""Steady-state groups of a flat-track test and the fits the data supports."""

from __future__ import annotations

import math

import numpy as np
import pytest

from models import load_tyre
from models.measured import Tolerances, split_sweeps, supported_fits
from models.measured.data import finalise
from models.measured.sweeps import levels
from models.measured.synthetic import flat_track_programme, synthetic_measurement
from tests.conftest import PRESETS

CAR = PRESETS / "tyres" / "mf52_205_60R15_car.tir"


@pytest.fixture(scope="module")
def data():
    return synthetic_measurement(load_tyre(CAR), seed=1)


def test_levels_split_at_gaps_and_drop_transitions():
    values = np.r_[np.full(30, 1000.0), np.linspace(1500, 2500, 5), np.full(30, 3000.0)]
    out = levels(values + np.tile([-40.0, 40.0], 65)[:65], 150.0, 20)
    assert set(out[:30]) == {0} and set(out[35:]) == {1}
    assert set(out[30:35]) == {-1}  # a ramp between two levels is no level


def test_flat_track_groups(data):
    sweeps = split_sweeps(data)
    # 4 loads × 3 cambers of α sweeps; the κ sweeps and combined runs fall into the γ = 0
    # groups of their loads (0.5, 1, 1.5 FNOMIN)
    assert len(sweeps.groups) == 12
    loads = sorted({round(g.Fz, -2) for g in sweeps.groups})
    assert loads == [2000, 4000, 6000, 8000]
    cambers = sorted({round(math.degrees(g.gamma), 1) for g in sweeps.groups})
    assert cambers == [0.0, 2.0, 4.0]
    nominal = sweeps.nearest(4000.0, 0.0)
    assert nominal.longitudinal > 300 and nominal.combined > 1000
    assert nominal.alpha_span == pytest.approx(math.radians(24), rel=1e-9)
    assert sweeps.nearest(7000.0, math.radians(3.5)).Fz == pytest.approx(8000, rel=0.01)
    # a load tolerance narrower than the load variation splits the levels apart
    fine = split_sweeps(data, Tolerances(Fz=1.0))
    assert len(fine.groups) < 12 or fine.transitional > 0


def test_supported_fits_say_why(data):
    sweeps = split_sweeps(data)
    support = {s.mode: s for s in supported_fits(data, sweeps)}
    assert list(support) == ["pure-fx", "pure-fy", "pure-mz", "combined-fxfy", "mx-my",
                             "combined-mz"]
    assert all(s.supported for s in support.values())
    assert support["pure-fy"].loads == 4 and support["pure-fy"].cambers == 3
    assert "one camber" in support["pure-fx"].reason
    # α sweeps only, no Fx: pure Fx unsupported, and the reason says which
    prog = flat_track_programme(4000.0, kappa_alphas_deg=(), combined_kappas=())
    lateral = synthetic_measurement(load_tyre(CAR), prog, seed=2)
    channels = {k: v for k, v in lateral.channels.items() if k != "Fx"}
    lateral = finalise("lat.csv", channels)
    support = {s.mode: s for s in supported_fits(lateral, split_sweeps(lateral))}
    assert not support["pure-fx"].supported and "no Fx channel" in support["pure-fx"].reason
    assert not support["combined-mz"].supported
    assert "κ sweeps at α ≠ 0" in support["combined-mz"].reason
    assert support["pure-fy"].supported
