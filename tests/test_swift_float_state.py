"""The SWIFT rig computes in plain floats: a numpy scalar among the rig's numbers would turn
every operation of the right-hand side into numpy-scalar arithmetic (the same numbers, but
the run took half as long again: the default axle height came from a state array)."""

from __future__ import annotations

import dataclasses

import numpy as np

from models import load_tyre, rdf
from models.swift import integrate
from models.swift.model import Rig
from models.swift.simulate import simulate
from tests.conftest import MANUAL_TYRE, PRESETS


def test_rig_numbers_are_floats_whatever_they_were_given_as():
    rig = Rig(speed=np.float64(10.0), height=np.float64(0.3), load=np.int64(4000),
              slip_angle=np.float32(0.01))
    numbers = [f.name for f in dataclasses.fields(rig) if f.type == "float"]
    assert "height" in numbers and "speed" in numbers
    assert all(type(getattr(rig, name)) is float for name in numbers)
    assert rig.height == 0.3 and rig.load == 4000.0


def test_the_right_hand_side_sees_only_floats(monkeypatch):
    """At the default height (solved from the state array) every number the right-hand
    side closes over, and every value it returns, is a Python float."""
    seen = {}
    original = integrate.Integrator.__init__

    def spy(self, model, h, coarse=1):
        original(self, model, h, coarse)
        seen["model"] = model

    monkeypatch.setattr(integrate.Integrator, "__init__", spy)
    tyre = load_tyre(MANUAL_TYRE)
    run = simulate(tyre, rdf.read_rdf(PRESETS / "roads" / "cleat_10x50mm.rdf"), speed=10.0,
                   duration=0.01, x0=0.5, increment=0.01)
    model = seen["model"]
    closed = dict(zip(model.rhs.__code__.co_freevars,
                      (cell.cell_contents for cell in model.rhs.__closure__), strict=True))
    numpy_scalars = {name for name, value in closed.items() if isinstance(value, np.generic)}
    assert numpy_scalars == set()
    assert type(run.rig.height) is float
    f = model.rhs(0.0, run.initial_state.tolist())
    assert {type(v) for v in f} == {float}
