"""MF-Tyre 6.x computes what no plot reads (models.mf6x.evaluate.DEFERRED: the 6.2 solve or
6.1 deflection, C_z, the contact patch, M_z0 of combined slip, K_z, the relaxation lengths)
only when one of them is read, and with ``outputs=`` only the named outputs."""

from __future__ import annotations

import importlib

import numpy as np
import pytest

from explorer.compute import CURVE_QUANTITIES, POINT_QUANTITIES
from models import mf6x
from models.mf6x import radius
from tests.mf6x_data import synthetic

ev6 = importlib.import_module("models.mf6x.evaluate")  # the module, not the function


def _gui_like_call(p6, **kw):
    loads = np.array([1500.0, 4000.0, 7000.0])[:, None]
    alpha = np.linspace(-0.3, 0.3, 101)
    return mf6x.evaluate(p6, loads, 0.05, alpha, 0.02, p=2.4e5, **kw)


@pytest.mark.parametrize("fittyp", [61.0, 62.0])
def test_curves_and_readout_need_no_loaded_radius(monkeypatch, fittyp) -> None:
    p6 = synthetic(FITTYP=fittyp)
    ev6.intermediate_names(ev6.parse_use_mode(4))  # cached once per mode (a full pass)
    calls: list[str] = []

    def counted(name):
        real = getattr(radius, name)

        def wrapper(*args, **kwargs):
            calls.append(name)
            return real(*args, **kwargs)
        return wrapper

    for name in ("loaded_radius_62", "deflection_61", "contact_patch"):
        monkeypatch.setattr(radius, name, counted(name))
    r = _gui_like_call(p6)
    for q in CURVE_QUANTITIES:
        assert np.all(np.isfinite(r[q])), q
    r.values_at(5, POINT_QUANTITIES)
    assert calls == []  # what the GUI reads
    rl = r["Rl"]  # first read: the group is computed, once
    assert calls == ["loaded_radius_62" if fittyp == 62.0 else "deflection_61", "contact_patch"]
    assert r["Cz"].shape == r["a"].shape == r["b"].shape == rl.shape == r.shape
    assert len(calls) == 2


@pytest.mark.parametrize("fittyp", [61.0, 62.0])
@pytest.mark.parametrize("use_mode", [4, -4, 3])
def test_the_deferred_group_equals_the_one_pass_values(fittyp, use_mode) -> None:
    """Deferred or not, the same values (the block path computes everything in one pass)
    and the same names in the same order."""
    p6 = synthetic(FITTYP=fittyp)
    r = _gui_like_call(p6, use_mode=use_mode)
    shape = r.shape
    deferred_names = r.names()
    flat = [np.array(np.broadcast_to(x, shape), dtype=float).reshape(-1)
            for x in (np.array([1500.0, 4000.0, 7000.0])[:, None], 0.05,
                      np.linspace(-0.3, 0.3, 101), 0.02, p6.LONGVL, 2.4e5, 0.0)]
    outputs, eager, _ = ev6._evaluate_arrays(p6, *flat, ev6.parse_use_mode(use_mode), True,
                                             full=True)
    assert deferred_names == list(eager)
    for q in (*ev6.DEFERRED, "Re", "Fx", "Fy", "Mz"):
        value = outputs[q] if q in outputs else eager[q]
        np.testing.assert_array_equal(np.asarray(r[q]).reshape(-1),
                                      np.broadcast_to(value, flat[0].shape), err_msg=q)


# -- outputs=: only the named outputs, from what they need -------------------------------
def _points(n: int, seed: int = 11):
    rng = np.random.default_rng(seed)
    return (np.concatenate([[0.0, 50.0], rng.uniform(100.0, 12000.0, n - 2)]),
            rng.uniform(-0.5, 0.5, n), rng.uniform(-0.5, 0.5, n), rng.uniform(-0.2, 0.2, n),
            rng.uniform(-3.0, 40.0, n), rng.uniform(1.0e5, 4.5e5, n), rng.uniform(-0.2, 0.2, n))


@pytest.mark.parametrize("turn_slip", [False, True])
@pytest.mark.parametrize("use_mode", [4, 3, 2, 1, -4])
def test_each_output_alone_equals_the_full_evaluation_with_turn_slip(turn_slip, use_mode):
    p6 = synthetic(FITTYP=62.0)
    Fz, kappa, alpha, gamma, Vx, p, phit = _points(300)
    kw = dict(p=p, phit=phit if turn_slip else None, turn_slip=turn_slip, use_mode=use_mode)
    full = mf6x.evaluate(p6, Fz, kappa, alpha, gamma, Vx, **kw)
    for names in [(n,) for n in ("Fx", "Fy", "Fz", "Mx", "My", "Mz")] + [("Fy", "Mz")]:
        part = mf6x.evaluate(p6, Fz, kappa, alpha, gamma, Vx, outputs=names, **kw)
        assert list(part) == [n for n in ("Fx", "Fy", "Fz", "Mx", "My", "Mz") if n in names]
        for name in names:
            np.testing.assert_array_equal(part[name], full[name], err_msg=name)


def test_outputs_alone_in_blocks_equal_the_full_evaluation():
    from models.blocks import BLOCK

    p6 = synthetic()
    Fz, kappa, alpha, gamma, Vx, p, _ = _points(BLOCK + 777)
    full = mf6x.evaluate(p6, Fz, kappa, alpha, gamma, 20.0, p=2.3e5)  # 0-d V_x and p
    for name in ("Fx", "Fy", "Mx", "My", "Mz"):
        part = mf6x.evaluate(p6, Fz, kappa, alpha, gamma, 20.0, p=2.3e5, outputs=[name])
        np.testing.assert_array_equal(part[name], full[name], err_msg=name)
    part = mf6x.evaluate(p6, Fz, kappa, alpha, gamma, Vx, p=p, outputs=["Fy"])
    np.testing.assert_array_equal(
        part["Fy"], mf6x.evaluate(p6, Fz, kappa, alpha, gamma, Vx, p=p)["Fy"])


def test_a_pure_fy_evaluation_skips_fx_mz_the_moments_and_the_radii(monkeypatch):
    from models.mf6x import aligning, moments, pure_slip

    p6 = synthetic(FITTYP=62.0)
    calls: list[str] = []
    spied = ((aligning, "coefficients"), (aligning, "aligning_torque"),
             (moments, "overturning"), (moments, "rolling_resistance"),
             (pure_slip, "longitudinal"), (radius, "effective_rolling_radius"),
             (radius, "loaded_radius_62"))
    for module, name in spied:
        original = getattr(module, name)

        def spy(*args, _name=name, _original=original, **kwargs):
            calls.append(_name)
            return _original(*args, **kwargs)

        monkeypatch.setattr(module, name, spy)
    alpha = np.linspace(-0.2, 0.2, 9)
    r = mf6x.evaluate(p6, 4000.0, 0.01, alpha, 0.0, outputs=("Fy",))
    assert calls == [] and list(r) == ["Fy"]
    mf6x.evaluate(p6, 4000.0, 0.01, alpha, 0.0, outputs=("Mx",))
    assert calls == ["overturning"]
    with pytest.raises(KeyError, match="was not computed"):
        r["Mz"]
