"""``Tyre.evaluate(outputs=...)``: each output asked alone (or in pairs) is the full
evaluation's value bit for bit, for every model of the registry, in every steady-state
USE_MODE, mirrored, with limits on and off, below FZMIN and lifted off; a result of
asked outputs holds just those and says so for anything else."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from models import load_tyre, registry
from models.result import OUTPUTS
from models.tyre import _takes_outputs
from tests.conftest import PRESETS
from tests.mf6x_data import MF61_FILE, MF62_FILE

CAR = PRESETS / "tyres" / "mf52_205_60R15_car.tir"
MC = PRESETS / "tyres" / "mfmc_120_70R17_front.tir"
SWIFT = PRESETS / "tyres" / "swift_205_60R15_manual.tir"
FILES = {
    registry.MF52.kind: CAR,
    registry.MC11.kind: MC,
    registry.SWIFT10.kind: SWIFT,
    registry.MF61.kind: MF61_FILE,
    registry.MF62.kind: MF62_FILE,
    registry.MF6X_AS_MF52.kind: MF62_FILE,
}


def _tyre(kind: str):
    path = FILES[kind]
    if not path.is_file():
        pytest.skip(f"{path} is absent (../shared/tyre-files)")
    return load_tyre(path, model=kind)


def _inputs(tyre, n: int = 400):
    """Loads from lift-off through below FZMIN to above FZMAX, slips past the ranges."""
    rng = np.random.default_rng(7)
    fz0 = tyre.params["FNOMIN"]
    Fz = np.concatenate([[-100.0, 0.0, 0.02 * fz0], rng.uniform(0.05, 2.5, n - 3) * fz0])
    kappa = rng.uniform(-0.4, 0.4, n)
    alpha = rng.uniform(-0.4, 0.4, n)
    gamma = rng.uniform(-0.6 if tyre.model == registry.MC11.kind else -0.1, 0.1, n)
    Vx = rng.uniform(5.0, 40.0, n)
    return Fz, kappa, alpha, gamma, Vx


def _same(a, b) -> bool:
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and np.array_equal(a, b, equal_nan=True)


@pytest.mark.parametrize("kind", list(FILES))
def test_each_output_alone_equals_the_full_evaluation_bit_for_bit(kind) -> None:
    tyre = _tyre(kind)
    Fz, kappa, alpha, gamma, Vx = _inputs(tyre)
    for use_mode, limits in itertools.product((0, 1, 2, 3, 4, -4, -2), (True, False)):
        full = tyre.evaluate(Fz, kappa, alpha, gamma, Vx, use_mode=use_mode, limits=limits)
        asked = [(name,) for name in OUTPUTS] + [("Fy", "Mz"), ("Fx", "My"), ("Fy", "Mx")]
        for names in asked:
            part = tyre.evaluate(Fz, kappa, alpha, gamma, Vx, use_mode=use_mode,
                                 limits=limits, outputs=names)
            for name in names:
                assert _same(part[name], full[name]), (kind, use_mode, limits, names, name)
            assert _same(part.clipped.any, full.clipped.any)


@pytest.mark.parametrize("kind", [registry.MF52.kind, registry.MC11.kind,
                                  registry.SWIFT10.kind])
def test_outputs_alone_in_blocks_equal_the_full_evaluation(kind) -> None:
    """Large inputs run in blocks (models.blocks): the asked path there too."""
    from models.blocks import BLOCK

    tyre = _tyre(kind)
    n = BLOCK + 1234
    rng = np.random.default_rng(3)
    Fz = rng.uniform(0.2, 2.0, n) * tyre.params["FNOMIN"]
    alpha = rng.uniform(-0.3, 0.3, n)
    kappa = np.float64(0.01)  # a 0-d input broadcast over the blocks
    full = tyre.evaluate(Fz, kappa, alpha, 0.02)
    for name in OUTPUTS:
        part = tyre.evaluate(Fz, kappa, alpha, 0.02, outputs=[name])
        assert _same(part[name], full[name]), name


@pytest.mark.parametrize("kind", [registry.MF52.kind, registry.MC11.kind])
def test_a_result_of_asked_outputs_holds_just_those(kind) -> None:
    tyre = _tyre(kind)
    part = tyre.evaluate(4000.0, 0.0, np.linspace(-0.2, 0.2, 5), 0.0, outputs={"Fy"})
    assert list(part) == ["Fy"] and "Mz" not in part and "Ky" not in part
    assert part.names() == []
    with pytest.raises(KeyError, match=r"'Mz' was not computed.*Fy only"):
        part["Mz"]
    with pytest.raises(AttributeError):
        part.Ky  # noqa: B018 - the access is the test
    assert part.Fy.shape == (5,)


def test_mf6x_backend_asked_outputs_when_it_has_the_path() -> None:
    """Until its backend has the ``outputs`` path, an MF 6.x tyre evaluates everything
    (the same values); with it, the result holds just the asked outputs."""
    tyre = _tyre(registry.MF61.kind)
    part = tyre.evaluate(4000.0, 0.0, 0.05, 0.0, outputs=("Fy",))
    if _takes_outputs(tyre.spec.backend()):
        assert list(part) == ["Fy"]
    else:
        assert set(OUTPUTS) <= set(part)


def test_unknown_outputs_are_refused_with_the_names() -> None:
    tyre = _tyre(registry.MF52.kind)
    with pytest.raises(ValueError, match=r"unknown output.*'Fq'.*Fx, Fy, Fz, Mx, My, Mz"):
        tyre.evaluate(4000.0, 0.0, 0.05, 0.0, outputs=("Fy", "Fq"))
    with pytest.raises(ValueError, match="not the string 'Fy'"):
        tyre.evaluate(4000.0, 0.0, 0.05, 0.0, outputs="Fy")


def test_outputs_only_skips_the_work_of_the_others(monkeypatch) -> None:
    """A pure-Fy evaluation computes no aligning moment, no Fx and no moments."""
    from models.mf52 import aligning, combined_moment, moments, pure_slip

    tyre = _tyre(registry.MF52.kind)
    calls: list[str] = []
    for module, name in ((aligning, "coefficients"), (combined_moment, "aligning_torque"),
                         (moments, "overturning"), (moments, "rolling_resistance"),
                         (pure_slip, "longitudinal")):
        original = getattr(module, name)

        def spy(*args, _name=name, _original=original, **kwargs):
            calls.append(_name)
            return _original(*args, **kwargs)

        monkeypatch.setattr(module, name, spy)
    tyre.evaluate(4000.0, 0.01, np.linspace(-0.2, 0.2, 9), 0.0, outputs=("Fy",))
    assert calls == []
    tyre.evaluate(4000.0, 0.01, np.linspace(-0.2, 0.2, 9), 0.0, outputs=("Mx",))
    assert calls == ["overturning"]
