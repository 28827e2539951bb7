"""The API's edits go through the same checker as loads and the GUI (issue 11, "one checker,
not four"): ``Tyre.with_params`` refuses a set that cannot be right with the load's message;
``check=False`` is for trial sets that are never handed to a user (a fit's steps)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from models import load_tyre
from models.errors import TyreFileError
from tests.conftest import PRESETS
from tests.test_param_checks_edits import _load_message

CAR = PRESETS / "tyres" / "mf52_205_60R15_car.tir"


@pytest.fixture(scope="module")
def car():
    return load_tyre(CAR)


@pytest.mark.parametrize(("key", "value", "file_value"), [
    ("FZMIN", 20000.0, "20000"),
    ("KPUMIN", 2.0, "2"),
])
def test_with_params_refuses_what_a_load_refuses(car, key, value, file_value):
    with pytest.raises(TyreFileError) as err:
        car.with_params(**{key: value})
    load = _load_message(key, file_value).removesuffix(
        " (strict=False or --lenient loads it anyway)")
    assert err.value.key == key
    assert err.value.message == f"{load}: the edit is not applied"


@pytest.mark.parametrize(("key", "value", "match"), [
    ("FNOMIN", -1.0, "nominal load must be positive"),
    ("UNLOADED_RADIUS", 0.0, "unloaded radius must be positive"),
])
def test_with_params_refuses_a_dimension_that_is_not_positive(car, key, value, match):
    with pytest.raises(TyreFileError, match=match) as err:
        car.with_params(**{key: value})
    assert err.value.key == key


def test_with_params_refuses_outputs_that_overflow(car):
    """λFz0 = 0.1 with PKX3 = 300: exp(p_Kx3·df_z) of (27) overflows."""
    edited = car.with_params(LFZO=0.1)
    with pytest.raises(TyreFileError, match="overflow"):
        edited.with_params(PKX3=300.0)


def test_unchecked_trial_sets_are_built_and_evaluate_as_written(car):
    trial = car.with_params(check=False, FZMIN=20000.0)
    assert trial.params["FZMIN"] == 20000.0  # the value as given, not a substitute
    out = trial.evaluate(Fz=4000.0, alpha=math.radians(3.0), kappa=0.0, gamma=0.0, Vx=16.7)
    assert np.isfinite(out["Fy"]).all()


def test_a_possible_edit_applies_and_keeps_the_file_s_other_values(car):
    edited = car.with_params(LMUY=0.9, FZMAX=car.params["FZMAX"] * 1.1)
    assert edited.params["LMUY"] == 0.9
    assert edited.params["FZMAX"] == pytest.approx(car.params["FZMAX"] * 1.1)
    assert edited.params["PDY1"] == car.params["PDY1"]
